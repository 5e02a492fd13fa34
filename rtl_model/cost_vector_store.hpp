// CostVectorStore (OpenCV mode): keeps every disparity's cost of a pixel until its winner is known, for the
// uniqueness check and the sub-pixel step. Beside the WtaTree: a delay line of ceil(log2 P) register stages of the
// P costs (the tree's levels), then the pixel register of D costs, filled group by group (with P < D the groups
// of one pixel arrive in turn) and the texture sum latched with the first group. Its output meets the tree's
// winner at the same edge.
// Ports: costs (from SadArray), texture (from TextureAccumulator), pixel_costs (to UniquenessChecker).
// Latency: ceil(log2 P) + 1 cycles, as WtaTree. Cost: ceil(log2 P) x P x costBits + D x costBits + textureSumBits
// register bits (plus the texture's delay line, textureSumBits per level).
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

class CostVectorStore : public ClockedBlock {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  ViewIn<bool> reset{"reset"};
  ViewIn<CostBeat> costs{"costs"};
  ViewIn<TextureBeat> texture{"texture"};
  ViewOut<PixelCostsBeat> pixel_costs{"pixel_costs"};

  CostVectorStore(sc_core::sc_module_name name, const stereo::PipelineConfig& config);
  void tick() override;  // one rising edge of clk (see ClockedBlock)

  long long registerBits(const stereo::PipelineConfig& config) const;
  Resources estimate(const stereo::PipelineConfig& config) const;

 private:
  const int parallel_units_;
  std::vector<CostBeat> delay_;                 // the tree's levels
  std::vector<std::uint32_t> delay_texture_;
  PixelCostsBeat out_;                          // the pixel register (drives pixel_costs)
};

}  // namespace rtl
