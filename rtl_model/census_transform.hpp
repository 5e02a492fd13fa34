// CensusTransform: the census transform of one image as a streaming block on the controller's slot bus (census
// cost only), one per image, in front of that image's LineBuffer.
//
// On the FPGA: a line buffer of the c - 1 previous rows in M4K (max_width words of c - 1 pixels, read at column x,
// written back shifted by one row, as LineBuffer does), a c x c window register of 8-bit pixels shifted by one
// column per new pixel, and c^2 - 1 comparators against the window's centre. For the pixel arriving at (x, y)
// the window spans columns x - c + 1 .. x and rows y - c + 1 .. y; it outputs the census vector of the window's
// centre (x - k, y - k), k = c / 2: bit n = 1 when the n-th neighbour in raster order (top row first, left to
// right, the centre skipped) is strictly darker than the centre. The transformed image thus follows the input
// k W + k pixels late; the controller's lag and validity count R = w / 2 + k rows and columns (timing.hpp), so a
// valid output's census windows never leave the image and never mix rows or frames. Vectors of pixels near the
// borders (windows that wrap) are computed all the same and only ever reach invalid outputs.
//
// Ports: slot_in (the controller's slot: pixel, column address), census (the slot and the vector, CensusBeat).
// Latency: 3 cycles (address/pixel register with the registered M4K read; the column into the window register;
// the comparators into the vector register). A slot without a new pixel passes through, the vector held.
// Cost: max_width x (c - 1) x 8 bits of block RAM; c^2 x 8 window register bits; c^2 - 1 8-bit comparators
// registered into the c^2 - 1 bit vector register; a 3-deep slot pipeline, column included (estimate()).
#pragma once

#include <cstdint>
#include <vector>

#include <systemc>

#include "clocked_block.hpp"
#include "port_view.hpp"
#include "line_buffer.hpp"
#include "m4k_ram.hpp"
#include "resources.hpp"
#include "stereo/config.hpp"
#include "stream.hpp"

namespace rtl {

class CensusTransform : public ClockedBlock {
 public:
  static constexpr int kLatency = 3;

  sc_core::sc_in<bool> clk{"clk"};
  ViewIn<bool> reset{"reset"};
  ViewIn<Slot> slot_in{"slot_in"};
  ViewOut<CensusBeat> census{"census"};

  // census_window: c, odd, 3..9.
  CensusTransform(sc_core::sc_module_name name, const stereo::PipelineConfig& config, int census_window, Image image);
  void tick() override;  // one rising edge of clk (see ClockedBlock)

  int vectorBits() const { return c_ * c_ - 1; }
  MemoryFootprint footprint() const;
  Resources estimate() const;
  void trace(sc_core::sc_trace_file* tf) const;

 private:
  CensusVector transform() const;
  // The same vector from one comparison of all window bytes at once (SSE2) and a bit transpose by table, for
  // windows of at most 64 pixels (c <= 7). Only where SSE2 exists; the loop above is the definition.
  CensusVector transformPacked() const;

  const int c_;
  const Image image_;
  const int slot_control_bits_;
  const int column_bits_;
  M4kRam ram_;
  Slot stage1_slot_;
  std::uint8_t stage1_px_ = 0;
  Slot stage2_slot_;
  // window_[i * c + j]: column i (0 = oldest, x - c + 1), row j (0 = top, y - c + 1); zero-padded to a multiple
  // of 16 bytes for transformPacked's loads (the padding is never written).
  std::vector<std::uint8_t> window_;
  // column_spread_[v]: the c bits of v (a column's comparisons, top row first) moved to bits 0, c, 2c, ...: the
  // column's place in the row-major vector before the centre is skipped (empty when transformPacked is not used).
  std::vector<std::uint64_t> column_spread_;
  CensusBeat out_;  // stage-3 register (drives census)
  int trace_read_address_ = 0;
};

}  // namespace rtl
