// Streaming interfaces of the pipeline, in the style of Altera's Avalon-ST video (ready latency 0).
//
// Transfer rules (every interface: left pixels in, right pixels in, disparities out):
//  1. A beat moves on a rising clock edge at which valid and ready are both high; at no other edge.
//  2. The writer holds data, startofpacket and endofpacket unchanged while valid is high and ready is low.
//  3. ready is a register output of the reader; the writer may raise valid whether ready is high or not.
//  4. A frame is one packet in raster order: startofpacket on its first beat (x = 0, y = 0), endofpacket on its
//     last (x = W - 1, y = H - 1), exactly W x H beats.
//  5. cfg_width and cfg_height (the frame's size, as an Avalon-ST video control packet would carry it) are
//     sampled with the left input's startofpacket beat and apply to that whole frame.
//  6. The left and right streams are independent: each moves by its own valid/ready; the pipeline pairs the
//     n-th left beat with the n-th right beat.
//  7. The disparity stream has one beat per input pixel, the same raster order and packet framing;
//     disp_invalid = 1 marks a pixel outside the valid region (its disp_data is 0).
//
// This header also defines the beats carried inside the pipeline between blocks (one sc_signal per bus).
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <string>
#include <vector>

#include <systemc>

#include "stereo/sad_config.hpp"

namespace rtl {

// The controller's per-cycle instruction to the datapath ("slot"): which pixel and disparity group is
// processed this cycle, and which output pixel (if any) leaves the pipeline with it.
struct Slot {
  bool work = false;          // a (pixel, disparity group) is processed in this slot
  bool new_column = false;    // first group of a pixel: the pixel pair enters the line buffers and windows
  std::uint8_t left_px = 0;   // the pair's pixels (meaningful with new_column)
  std::uint8_t right_px = 0;
  std::uint16_t column = 0;   // x of the pixel: the line buffers' address
  std::uint16_t group = 0;    // disparity group g: this slot evaluates disparities [g P, (g + 1) P)
  bool emit = false;          // an output pixel leaves with this slot
  bool emit_from_work = false;// ... carrying this slot's winner (else a flushed border pixel)
  bool out_invalid = false;   // the output pixel's flag
  bool out_sop = false;
  bool out_eop = false;
  // Left-right check and median (stereo::PipelineConfig::delayedOutput()): the pixel whose disparity this slot's
  // beat carries at that point of the pipeline lies in the valid region and passed the checks so far. The
  // controller sets it for the pixel whose window the slot completes; LrCheck and MedianFilter rewrite it for the
  // pixel they output.
  bool pixel_valid = false;
  // SGM (PipelineConfig sad.sgm()): the column of the pixel the slot's window centres on (its raster position
  // R W + R pixels back, so a row's first R slots carry the previous row's last centres), and which neighbours the
  // aggregation may take: bit i set when q = p - r of path sgm_path::kOrder[i] lies in this frame's valid region V,
  // bit kSgmCentreInRegion when p itself does, kSgmCentreLastColumn when xc = W - 1. The controller sets both on
  // every work slot; 0 without SGM.
  std::uint16_t sgm_centre = 0;
  std::uint16_t sgm_region = 0;

  // Every field, compared as the slot's bytes (the fields leave no padding: see the static_assert below); the
  // kernel compares each bus's old and new beat at every write.
  bool operator==(const Slot& o) const { return std::memcmp(this, &o, sizeof(Slot)) == 0; }
};
static_assert(sizeof(Slot) == 8 * sizeof(bool) + 2 * sizeof(std::uint8_t) + 4 * sizeof(std::uint16_t),
              "Slot::operator== compares bytes: the fields must leave no padding");

// Slot::sgm_region's bit for the centre pixel p itself (bits 0 .. 3 are the paths' neighbours q), and the bit set
// when the centre is the row's last column (the row memories' next read wraps to column 0).
constexpr std::uint16_t kSgmCentreInRegion = 1u << stereo::sgm_path::kCount;
constexpr std::uint16_t kSgmCentreLastColumn = 1u << (stereo::sgm_path::kCount + 1);

// A slot that carries one pixel of the stream downstream of the WtaTree (LrCheck, MedianFilter): the last group
// of an input pixel, or a flush slot (which carries no work; with delayed output the controller issues the flush
// on slots of its own).
inline bool endsPixel(const Slot& s, int groups) { return s.work ? s.group == groups - 1 : s.emit; }
// The first slot of such a pixel (the same slot when D / P = 1).
inline bool startsPixel(const Slot& s) { return s.work ? s.group == 0 : s.emit; }

// A column bus is kColumnLanes pixels wide; lanes beyond the window are tied to 0 (they add nothing to a SAD).
constexpr int kColumnLanes = 32;
static_assert(kColumnLanes >= stereo::Limits::kMaxWindow, "the column bus must carry the largest window");
// The lanes a window of up to 16 rows occupies (the SAD units then add only these).
constexpr int kNarrowLanes = 16;

// Line-buffer output: one image column of `window` pixels, oldest row first, current row last.
struct ColumnBeat {
  Slot slot;
  std::array<std::uint8_t, kColumnLanes> px{};
  bool operator==(const ColumnBeat& o) const { return slot == o.slot && px == o.px; }
};

// Census cost (stereo::CostFunction::kCensus): one pixel's census vector of c^2 - 1 bits (at most 80, c = 9),
// bit k in bit k % 64 of word k / 64.
struct CensusVector {
  std::uint64_t lo = 0;
  std::uint64_t hi = 0;
  bool operator==(const CensusVector& o) const { return lo == o.lo && hi == o.hi; }
  bool operator!=(const CensusVector& o) const { return !(*this == o); }
};
inline int hammingDistance(const CensusVector& a, const CensusVector& b) {
  return __builtin_popcountll(a.lo ^ b.lo) + __builtin_popcountll(a.hi ^ b.hi);
}

// CensusTransform output: the slot and the census vector of the pixel the transform's window centres on
// (meaningful with new_column).
struct CensusBeat {
  Slot slot;
  CensusVector vector;
  bool operator==(const CensusBeat& o) const { return slot == o.slot && vector == o.vector; }
};

// Line-buffer output in census mode: one column of `window` census vectors, oldest row first (lanes beyond the
// window 0).
struct CensusColumnBeat {
  Slot slot;
  std::array<CensusVector, kColumnLanes> v{};
  bool operator==(const CensusColumnBeat& o) const { return slot == o.slot && v == o.v; }
};

// An input or output port a block has only in some configurations (the census ports in SAD mode stay unbound).
template <typename T>
using OptionalIn = sc_core::sc_port<sc_core::sc_signal_in_if<T>, 1, sc_core::SC_ZERO_OR_MORE_BOUND>;
template <typename T>
using OptionalOut = sc_core::sc_port<sc_core::sc_signal_inout_if<T>, 1, sc_core::SC_ZERO_OR_MORE_BOUND>;

// SAD array output: the window costs of the slot's disparity group, unit u -> disparity g P + u.
struct CostBeat {
  Slot slot;
  std::vector<std::uint32_t> cost;
  bool operator==(const CostBeat& o) const { return slot == o.slot && cost == o.cost; }
};

// A disparity (or an OpenCV code) with its valid flag, as the blocks after the tree keep one per column in block RAM
// (the median's rows, the hole fill's row above, the OpenCV check's votes): on the FPGA a word of disparityBits()
// + 1 bits; in the simulation's M4kRam words kBytes bytes, the value's two little-endian bytes and the flag.
struct DisparityCell {
  static constexpr int kBytes = 3;
  std::uint16_t disparity = 0;
  bool valid = false;

  static DisparityCell load(const std::uint8_t* word) {
    return DisparityCell{static_cast<std::uint16_t>(word[0] | (word[1] << 8)), word[2] != 0};
  }
  void store(std::uint8_t* word) const {
    word[0] = static_cast<std::uint8_t>(disparity & 0xFF);
    word[1] = static_cast<std::uint8_t>(disparity >> 8);
    word[2] = valid ? 1 : 0;
  }
};

// Winner-take-all output: the best disparity over the groups evaluated so far for the slot's pixel.
struct WinnerBeat {
  Slot slot;
  std::uint16_t disparity = 0;
  std::uint32_t cost = 0;
  bool operator==(const WinnerBeat& o) const {
    return slot == o.slot && disparity == o.disparity && cost == o.cost;
  }
};

// OpenCV mode. TextureAccumulator output: the window's texture sum sum |P_L - cap| of the slot's pixel.
struct TextureBeat {
  Slot slot;
  std::uint32_t texture = 0;
  bool operator==(const TextureBeat& o) const { return slot == o.slot && texture == o.texture; }
};

// CostVectorStore output, aligned with the WtaTree's winner: all D costs of the slot's pixel (complete on its
// last group) and its texture sum.
struct PixelCostsBeat {
  Slot slot;
  std::vector<std::uint32_t> cost;
  std::uint32_t texture = 0;
  bool operator==(const PixelCostsBeat& o) const { return slot == o.slot && cost == o.cost && texture == o.texture; }
};

// UniquenessChecker output: the winner with the costs the sub-pixel step needs; rejections are folded into
// slot.out_invalid.
struct CheckedBeat {
  Slot slot;
  std::uint16_t disparity = 0;
  std::uint32_t best = 0, prev = 0, next = 0;  // costs at d, d - 1, d + 1
  bool operator==(const CheckedBeat& o) const {
    return slot == o.slot && disparity == o.disparity && best == o.best && prev == o.prev && next == o.next;
  }
};

std::ostream& operator<<(std::ostream& os, const Slot& s);
std::ostream& operator<<(std::ostream& os, const TextureBeat& b);
std::ostream& operator<<(std::ostream& os, const PixelCostsBeat& b);
std::ostream& operator<<(std::ostream& os, const CheckedBeat& b);
std::ostream& operator<<(std::ostream& os, const ColumnBeat& b);
std::ostream& operator<<(std::ostream& os, const CostBeat& b);
std::ostream& operator<<(std::ostream& os, const WinnerBeat& b);
std::ostream& operator<<(std::ostream& os, const CensusBeat& b);
std::ostream& operator<<(std::ostream& os, const CensusColumnBeat& b);

// Trace the fields that matter on a waveform (flags, address, group, winner).
void sc_trace(sc_core::sc_trace_file* tf, const Slot& s, const std::string& name);
void sc_trace(sc_core::sc_trace_file* tf, const ColumnBeat& b, const std::string& name);
void sc_trace(sc_core::sc_trace_file* tf, const CostBeat& b, const std::string& name);
void sc_trace(sc_core::sc_trace_file* tf, const WinnerBeat& b, const std::string& name);
void sc_trace(sc_core::sc_trace_file* tf, const TextureBeat& b, const std::string& name);
void sc_trace(sc_core::sc_trace_file* tf, const PixelCostsBeat& b, const std::string& name);
void sc_trace(sc_core::sc_trace_file* tf, const CheckedBeat& b, const std::string& name);
void sc_trace(sc_core::sc_trace_file* tf, const CensusBeat& b, const std::string& name);
void sc_trace(sc_core::sc_trace_file* tf, const CensusColumnBeat& b, const std::string& name);

}  // namespace rtl
