// UniquenessChecker (OpenCV mode): cv::StereoBM's texture and uniqueness tests on the winner, and the selection of
// the neighbouring costs for the sub-pixel step. With the winner d and its cost m (from WtaTree) and all D costs
// (from CostVectorStore):
//   texture:    rejected when texture < textureThreshold (strict; 0 rejects nothing);
//   uniqueness: (ratio > 0) thresh = m + m * ratio / 100 (integers), rejected when any disparity other than
//               d - 1, d, d + 1 costs <= thresh.
// A rejection sets the slot's out_invalid (OpenCV's FILTERED); with the left-right check (BmLrCheck, delayed output)
// it clears slot.pixel_valid, which travels with the pixel.
// Ports: winner, pixel_costs in; checked out. Latency: 1 cycle (D comparators and their OR tree in one stage).
// Cost: one 18 x 18 multiplier (m * ratio) and a divide by 100 as a multiply by its reciprocal, D costBits
// comparators, a D-input OR tree, a textureSumBits comparator, two D:1 costBits multiplexers (d - 1, d + 1).
#pragma once

#include <systemc>

#include "clocked_block.hpp"
#include "port_view.hpp"
#include "resources.hpp"
#include "stereo/config.hpp"
#include "stream.hpp"

namespace rtl {

class UniquenessChecker : public ClockedBlock {
 public:
  static constexpr int kLatency = 1;

  sc_core::sc_in<bool> clk{"clk"};
  ViewIn<bool> reset{"reset"};
  ViewIn<WinnerBeat> winner{"winner"};
  ViewIn<PixelCostsBeat> pixel_costs{"pixel_costs"};
  ViewOut<CheckedBeat> checked{"checked"};

  UniquenessChecker(sc_core::sc_module_name name, const stereo::PipelineConfig& config);
  void tick() override;  // one rising edge of clk (see ClockedBlock)
  Resources estimate() const;

 private:
  const stereo::PipelineConfig config_;
  const stereo::BmConfig bm_;
  const bool delayed_;  // the left-right check follows: rejections clear slot.pixel_valid
  CheckedBeat out_;
};

}  // namespace rtl
