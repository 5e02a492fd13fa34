// What the SystemC tools (stereo_tb, stereo_dse, stereo_bench, stereo_synth) share beyond stereo/cli.hpp: the
// library versions their --version prints. Their main() is sc_tool_main.cpp, which keeps SystemC's banner out.
#pragma once

#include <vector>

#include <opencv2/core/utility.hpp>
#include <systemc>

#include "stereo/cli.hpp"

namespace tb {

inline std::vector<stereo::LibraryVersion> toolLibraries() {
  return {{"SystemC", sc_core::sc_release()}, {"OpenCV", cv::getVersionString()}};
}

}  // namespace tb
