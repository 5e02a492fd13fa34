// MedianFilter: the 3 x 3 median of the disparity map (PipelineConfig median 3), the last block before
// DisparityOutput (after LrCheck when both are on).
//
// On the FPGA: two lines of disparities in M4K (max_width words of two (disparityBits + 1)-bit entries: disparity
// and valid flag; read at the pixel's column, written back shifted by one row, as LineBuffer does), a 3 x 3
// window register and a median network of 19 compare-exchange cells (the classic median-of-9 network) with the
// all-valid AND. In stream order (stream.hpp's endsPixel: one position per pixel, including a frame's flush),
// when pixel p enters the window's lower right corner the window's centre is pixel q = p - W - 1: q leaves with
// the median of the nine when q and its eight neighbours are all valid, else unchanged. Valid pixels keep a column
// >= 1 and <= W - 2 and a row >= 1 and <= H - 2, so an all-valid window never wraps a row or mixes frames.
// The outputs follow the input by W + 1 more pixels: the controller's lag counts them (timing.hpp).
// The network spans two register stages: its first 15 cells (five layers: each column sorted, then the largest
// minimum at position 6, the smallest maximum at 2 and the medians' median begun at 4 and 7) leave the median among
// positions kKept = {2, 4, 6, 7}, registered with the all-valid flag and the centre; the last four cells (a chain
// through position 4: the medians' median, then the median of the three) pick it in front of the output register.
// All 19 in one stage were the design's deepest path (nine cells in series, ~38 MHz by stereo_synth's delays).
// Ports: in (the winner beat of each pixel: disparity and slot.pixel_valid), out (pixel q's beat, the slot's other
// fields those of the slot that brought p).
// Latency: 4 cycles (address/register with the registered M4K read; the column into the window; the network's
// first 15 cells into the kept register; its last 4 into the output register), plus W + 1 pixels of lag.
// Cost: max_width x 2 (disparityBits + 1) bits of block RAM; 9 (disparityBits + 1) window register bits; 19
// compare-exchange cells (a disparityBits comparator and two 2:1 muxes each), the 9-input AND, the kept register
// (4 disparityBits + 1 bits behind their LUTs, the centre's disparityBits + 1 of their own), the output select and
// register; the slot pipeline (estimate()).
#pragma once

#include <array>
#include <cstdint>

#include <systemc>

#include "clocked_block.hpp"
#include "port_view.hpp"
#include "m4k_ram.hpp"
#include "resources.hpp"
#include "stereo/config.hpp"
#include "stream.hpp"

namespace rtl {

class MedianFilter : public ClockedBlock {
 public:
  static constexpr int kLatency = 4;
  static constexpr int kCompareExchanges = 19;
  static constexpr int kFrontExchanges = 15;  // the network's cells before its register stage
  // The positions the last four cells read (the other five leave the network after the first 15).
  static constexpr std::array<int, 4> kKept{2, 4, 6, 7};

  sc_core::sc_in<bool> clk{"clk"};
  ViewIn<bool> reset{"reset"};
  ViewIn<WinnerBeat> in{"in"};
  ViewOut<WinnerBeat> out{"out"};

  MedianFilter(sc_core::sc_module_name name, const stereo::PipelineConfig& config);
  void tick() override;  // one rising edge of clk (see ClockedBlock)

  MemoryFootprint footprint() const;
  Resources estimate() const;
  void trace(sc_core::sc_trace_file* tf) const;

  // The median network on nine values (the same 19 compare-exchanges as the hardware, in its two stages):
  // medianFront runs the first 15 and returns the values at kKept, medianBack runs the last 4 on them.
  static std::uint16_t median9(const std::array<std::uint16_t, 9>& v);
  static std::array<std::uint16_t, 4> medianFront(std::array<std::uint16_t, 9> v);
  static std::uint16_t medianBack(const std::array<std::uint16_t, 4>& kept);

 private:
  using Cell = DisparityCell;
  const stereo::PipelineConfig config_;
  const int groups_;
  M4kRam ram_;  // words: [row y - 2, row y - 1], a Cell each
  Slot stage1_slot_;
  Cell stage1_cell_;
  bool stage1_event_ = false;
  Slot stage2_slot_;
  bool stage2_event_ = false;
  std::array<Cell, 9> window_{};  // window_[i * 3 + j]: column i (0 = oldest), row j (0 = top)
  Slot stage3_slot_;
  bool stage3_event_ = false;
  std::array<std::uint16_t, 4> stage3_kept_{};  // medianFront of the window
  bool stage3_all_valid_ = false;
  Cell stage3_centre_;
  WinnerBeat out_;
};

}  // namespace rtl
