// MatchingCost: what the SAD units' lanes compare, read once from the configuration: 8-bit pixels by absolute
// difference (the SAD mode), or census vectors of c^2 - 1 bits by Hamming distance (stereo cost census). The line
// buffers, window registers, SAD units and their estimates take it as their one cost-function parameter.
#pragma once

#include "stereo/config.hpp"

namespace rtl {

struct MatchingCost {
  bool census = false;
  int census_window = 0;  // c (odd, 3..9) with census
  int element_bits = 8;   // PipelineConfig::bufferedPixelBits() with census (c^2 - 1)

  // Bits of one element on the line buffers' words and the window registers: a pixel or a census vector.
  int elementBits() const { return element_bits; }
  int censusRadius() const { return census ? census_window / 2 : 0; }

  static MatchingCost of(const stereo::PipelineConfig& config);
  // Census with c (block tests).
  static MatchingCost censusOf(int c) { return MatchingCost{true, c, c * c - 1}; }
};

}  // namespace rtl
