#include "matching_cost.hpp"

namespace rtl {

MatchingCost MatchingCost::of(const stereo::PipelineConfig& config) {
  MatchingCost m;
  m.census = config.sad.census();
  m.census_window = m.census ? config.sad.census_window : 0;
  m.element_bits = m.census ? config.bufferedPixelBits() : 8;
  return m;
}

}  // namespace rtl
