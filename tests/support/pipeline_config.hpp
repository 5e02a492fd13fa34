// A PipelineConfig from its four structural numbers, for tests (mode and BM parameters keep their defaults).
#pragma once

#include "stereo/config.hpp"

namespace testcfg {

inline stereo::PipelineConfig pipeline(int window, int disparities, int units, int max_width = 1024) {
  stereo::PipelineConfig c;
  c.sad.window = window;
  c.sad.disparities = disparities;
  c.parallel_units = units;
  c.max_width = max_width;
  return c;
}

}  // namespace testcfg
