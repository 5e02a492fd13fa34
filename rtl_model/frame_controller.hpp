// FrameController: the pipeline's FSM. It takes pixel pairs from the two input streams, counts rows and
// columns, generates each output pixel's validity, start and end of frame, and issues one slot per cycle to the
// datapath: a (pixel, disparity group) to process and, independently, at most one output pixel to emit.
//
// - Inputs: each stream lands in a 2-entry FIFO with a registered ready; a pair is taken when both hold a beat.
// - Sweeps: each pixel takes D / P slots (groups 0 .. D/P - 1); the input is back-pressured meanwhile.
// - Output order: pixel k of a W x H frame completes output pixel k - (rW + r) (r = w / 2): the window centred
//   r rows and r columns back. The first rW + r pixels of a frame complete none; after its last pixel the
//   controller flushes rW + r border pixels (all invalid), riding on the next frame's slots that emit nothing
//   (frame n + 1 enters while frame n's last rows leave), or on slots of their own.
// - Validity: output (xc, yc) is valid iff rows r <= yc < H - r and columns D - 1 + r <= xc < W - r, i.e. iff the
//   completing input pixel has y >= 2r and x >= D - 1 + 2r.
// - Credits: at most fifoDepth output pixels are in flight between here and the sink.
// - Protocol checks: a frame must start with startofpacket on both inputs, end with endofpacket on both at pixel
//   W x H, and have a supported size (with SGM row paths also W >= sgmMinWidth()); a violation raises
//   status_error (sticky) with the first error's code.
//   Pixels before a valid startofpacket are dropped.
//
// Ports: left_*/right_* (Avalon-ST in), cfg_width/cfg_height (sampled with the left startofpacket beat),
// slot (to the datapath), credit_return (from DisparityOutput), status_error, status_code.
// Census cost: every r above is the margin R = r + c / 2 (the CensusTransform delays the transformed image by
// R - r rows and columns). Delayed output (left-right check and/or median, PipelineConfig::sad.extended() stages
// after the tree): the outputs lag by E = (D - 1 with the check) + (W + 1 with the median) more pixels, so output
// pixel k - (R W + R + E) leaves with input pixel k, its validity from its own position; each work slot carries
// in pixel_valid the validity of the pixel its window completes; and a frame's R W + R + E last outputs are
// flushed on slots of their own (no next-frame work beside them), each carrying one stream position through
// LrCheck and MedianFilter (emit_from_work set, its column the position's), the next frame waiting meanwhile.
// SGM: each work slot carries its window's centre column and which path neighbours lie in V (Slot::sgm_region),
// and an emitting pixel takes its credit before its first group so its D / P slots follow back to back.
// Latency: 2 cycles (input FIFO register, slot register). Cost: two 2-entry FIFOs, left entries 10 + 32 bits
// (pixel, sop, eop, and the 16-bit frame size fields sampled with the beat), right entries 10 bits; the frame's
// width in bitsFor(max_width) bits and height in 14 (up to Limits::kMaxHeight = 8192); a column counter of
// columnBits() = bitsFor(max_width - 1) bits and a 13-bit row counter; the flush counter (loaded with r W + r, a
// constant product: no multiplier), a credit counter, the sweep counter, the frame-size and tag comparators;
// with delayed output the output's column, row and flush-column counters, their wraps at W and the region
// comparisons; with SGM the centre column's adders and the region comparators (estimate() in frame_controller.cpp).
#pragma once

#include <array>
#include <cstdint>

#include <systemc>

#include "avalon_st.hpp"
#include "clocked_block.hpp"
#include "port_view.hpp"
#include "register_fifo.hpp"
#include "resources.hpp"
#include "stereo/config.hpp"
#include "stream.hpp"

namespace rtl {

enum class ControllerState : int { kIdle = 0, kRun = 1 };

enum class ProtocolError : std::uint8_t {
  kNone = 0,
  kMissingStartOfPacket = 1,  // a pixel arrived outside a frame
  kUnexpectedStartOfPacket = 2,
  kEndOfPacketMismatch = 3,   // endofpacket missing at pixel W x H, or present elsewhere
  kUnsupportedFrameSize = 4,  // cfg_width/cfg_height outside what the elaborated design accepts
  kOutputOverflow = 5,        // output FIFO overflow (a design bug; never expected)
  kUpstreamError = 6,         // a block before the controller (OpenCV mode: a prefilter) saw a bad stream
};

// The states' and codes' names, indexed by value, for waveform viewers (the testbench's GTKWave translate filters).
inline constexpr std::array<const char*, 2> kControllerStateNames{"IDLE", "RUN"};
inline constexpr std::array<const char*, 7> kProtocolErrorNames{
    "NONE", "MISSING_SOP", "UNEXPECTED_SOP", "EOP_MISMATCH", "UNSUPPORTED_SIZE", "OUTPUT_OVERFLOW", "UPSTREAM_ERROR"};
static_assert(static_cast<int>(ControllerState::kRun) + 1 == kControllerStateNames.size());
static_assert(static_cast<int>(ProtocolError::kUpstreamError) + 1 == kProtocolErrorNames.size());

class FrameController : public ClockedBlock {
 public:
  static constexpr int kLatency = 2;
  static constexpr int kInputFifoDepth = 2;

  sc_core::sc_in<bool> clk{"clk"};
  ViewIn<bool> reset{"reset"};
  StreamIn<std::uint8_t> left{"left_"};  // left_data, left_valid, left_ready, left_sop, left_eop
  StreamIn<std::uint8_t> right{"right_"};
  ViewIn<std::uint16_t> cfg_width{"cfg_width"};
  ViewIn<std::uint16_t> cfg_height{"cfg_height"};
  ViewOut<Slot> slot{"slot"};
  ViewIn<bool> credit_return{"credit_return"};
  ViewIn<bool> output_overflow{"output_overflow"};
  ViewIn<bool> upstream_error{"upstream_error"};
  ViewOut<bool> status_error{"status_error"};
  ViewOut<std::uint8_t> status_code{"status_code"};

  FrameController(sc_core::sc_module_name name, const stereo::PipelineConfig& config, int output_fifo_depth);
  void tick() override;  // one rising edge of clk (see ClockedBlock)

  void trace(sc_core::sc_trace_file* tf) const;
  // Estimated cost on a Cyclone II (resources.hpp); formula in frame_controller.cpp.
  Resources estimate() const;

 private:
  struct Beat {
    std::uint8_t px = 0;
    bool sop = false;
    bool eop = false;
    std::uint16_t width = 0;
    std::uint16_t height = 0;
  };
  // The output pixel (if any) a slot carries.
  struct Tag {
    bool emit = false;
    bool invalid = true;
    bool sop = false;
    bool eop = false;
  };

  void clear();
  void raise(ProtocolError e);
  // Takes the pair at the FIFO heads into the frame: returns false when it was dropped (outside a frame).
  bool admitPair();
  Tag tagOf(int x, int y) const;
  [[gnu::noinline]] Tag delayedTagOf(long long k) const;  // with delayed output (kept out of the SAD path)

  const stereo::PipelineConfig config_;
  const int sweeps_;
  const int radius_;    // the margin R: r, + c / 2 with census
  const bool delayed_;  // left-right check or median on
  const bool sgm_;      // SGM aggregation: Slot::sgm_centre and sgm_region, and an emitting pixel's slots unbroken
  const int min_sgm_width_;  // PipelineConfig::sgmMinWidth(): with row paths, their memories' write-to-read distance
  void setSgmFields(Slot& s) const;  // for the pair at (x_, y_)
  long long extraLag() const;  // E
  const int output_fifo_depth_;
  RegisterFifo<Beat, kInputFifoDepth> left_fifo_, right_fifo_;
  ControllerState state_ = ControllerState::kIdle;
  // Frame being received.
  int width_ = 0, height_ = 0;
  int x_ = 0, y_ = 0;  // position of the next pixel
  // Pixel being swept.
  bool pixel_active_ = false;
  int next_group_ = 0;
  Slot pixel_slot_;     // its slot (group 0 form)
  Tag pixel_tag_;       // the output it completes, emitted with its last group
  bool pixel_ends_frame_ = false;
  int pixel_flush_ = 0; // border pixels its frame leaves to flush
  // Delayed output: the next flushed output's index in its frame and its stream column.
  long long flush_index_ = 0;
  int flush_column_ = 0;
  // Output bookkeeping.
  int flush_remaining_ = 0;
  int in_flight_ = 0;
  bool error_ = false;
  ProtocolError code_ = ProtocolError::kNone;
  int trace_state_ = 0;
};

}  // namespace rtl
