// TextureAccumulator (OpenCV mode): cv::StereoBM's texture measure, the window sum of |P_L - cap| over the
// prefiltered left image, in the same incremental column-sum form as a SadUnit with the right column tied to cap:
//   C(x) = sum over the w rows of |P_L(x, row) - cap|,   T(x) = T(x - 1) + C(x) - C(x - w).
// It reads the left line buffer's column bus beside the SadArray and keeps its three register stages, so its
// output is aligned with the SadArray's costs. Updated once per pixel (on its first group's slot).
// Ports: left_column (from the left LineBuffer), texture (to the CostVectorStore). Latency: 3 cycles.
// Cost: w absolute differences against a constant, a w-input adder tree, one add and one subtract of
// textureSumBits, w + 1 registers of textureSumBits.
#pragma once

#include <cstdint>
#include <vector>

#include <systemc>

#include "clocked_block.hpp"
#include "port_view.hpp"
#include "resources.hpp"
#include "stereo/config.hpp"
#include "stream.hpp"

namespace rtl {

class TextureAccumulator : public ClockedBlock {
 public:
  static constexpr int kLatency = 3;

  sc_core::sc_in<bool> clk{"clk"};
  ViewIn<bool> reset{"reset"};
  ViewIn<ColumnBeat> left_column{"left_column"};
  ViewOut<TextureBeat> texture{"texture"};

  TextureAccumulator(sc_core::sc_module_name name, const stereo::PipelineConfig& config);
  void tick() override;  // one rising edge of clk (see ClockedBlock)
  Resources estimate() const;

 private:
  const stereo::PipelineConfig config_;
  const int window_;
  const int cap_;
  const std::uint32_t mask_;
  Slot stage1_slot_, stage2_slot_;
  std::array<std::uint8_t, kColumnLanes> column_{};
  std::uint32_t column_sum_ = 0;
  std::vector<std::uint32_t> history_;  // the last w column sums (a shift register on the FPGA)
  int oldest_ = 0;
  TextureBeat out_;
};

}  // namespace rtl
