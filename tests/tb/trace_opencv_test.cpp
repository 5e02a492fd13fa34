// The VCD trace in the OpenCV mode: the prefilters' registers and the buses the OpenCV blocks add are declared
// (the SAD mode's trace is Trace.VcdHoldsPortsAndInternals).
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "golden/bm.hpp"
#include "sim_support.hpp"

namespace {

TEST(TraceOpenCvMode, VcdHoldsThePrefiltersAndTheOpenCvBuses) {
  tb::SimOptions options;
  options.config = simtest::pipeline(5, 16, 16, 64);
  options.config.mode = stereo::Mode::kOpenCvBm;
  options.vcd_path = ::testing::TempDir() + "/stereo_trace_opencv_test.vcd";
  auto [l, r] = simtest::makePair(simtest::SceneKind::kSynthetic, 40, 12, 3, 16);
  const tb::SimResult result =
      tb::runSimulation(options, {tb::Frame{l, r, golden::computeBm(l, r, options.config.bmConfig())}});
  simtest::expectVerified(result);
  std::ifstream in(options.vcd_path);
  ASSERT_TRUE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  const std::string vcd = text.str();
  for (const char* name : {"flush_remaining", "fifo_count", "work", "disparity", "best"})
    EXPECT_TRUE(std::regex_search(vcd, std::regex(std::string("\\$var wire +[0-9]+ +[^ ]+ +") + name +
                                                  "( \\[[0-9:]+\\])? +\\$end")))
        << name;
  // The OpenCV buses by their hierarchical names (scopes checked and coded under dut).
  EXPECT_NE(vcd.find("$scope module checked $end"), std::string::npos);
  EXPECT_NE(vcd.find("$scope module coded $end"), std::string::npos);
}

}  // namespace
