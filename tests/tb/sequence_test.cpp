// Frames in sequence: back-to-back frames of one size (no bubble between them, steady state as documented),
// frames of different sizes one after another (the flush of a wide frame overlapping a narrow one), and the VCD
// trace.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "sim_support.hpp"

namespace {

TEST(Sequence, TwoFramesBackToBackWithoutABubble) {
  tb::SimOptions options;
  options.config = simtest::pipeline(9, 64, 64);
  std::vector<tb::Frame> frames{simtest::makeFrame(simtest::SceneKind::kSynthetic, 333, 97, 1, options.config.sad),
                                simtest::makeFrame(simtest::SceneKind::kSynthetic, 333, 97, 2, options.config.sad)};
  const tb::SimResult r = tb::runSimulation(options, frames);
  simtest::expectVerified(r);
  simtest::expectTimingFormulas(r, options.config, 333, 97);
  ASSERT_EQ(r.timing.size(), 2u);
  // One pixel per clock across the frame boundary.
  EXPECT_EQ(r.timing[1].first_input, r.timing[0].last_input + 1);
  EXPECT_EQ(r.timing[0].last_input - r.timing[0].first_input + 1, 333LL * 97);
  // Frame 1's first output follows frame 0's flush directly.
  EXPECT_EQ(r.timing[1].first_output, r.timing[0].last_output + 1);
}

TEST(Sequence, FramesOfDifferentSizes) {
  tb::SimOptions options;
  options.config = simtest::pipeline(9, 32, 32, 400);
  const std::vector<std::pair<int, int>> sizes{{333, 97}, {41, 9}, {150, 33}, {99, 61}, {333, 20}, {41, 30}};
  std::vector<tb::Frame> frames;
  std::uint32_t seed = 1;
  for (auto [w, h] : sizes)
    frames.push_back(simtest::makeFrame(w < 60 ? simtest::SceneKind::kNoise : simtest::SceneKind::kSynthetic, w, h,
                                        seed++, options.config.sad));
  const tb::SimResult r = tb::runSimulation(options, frames);
  simtest::expectVerified(r);
  long long pixels = 0;
  for (auto [w, h] : sizes) pixels += static_cast<long long>(w) * h;
  EXPECT_EQ(r.compared_pixels, pixels);
  for (std::size_t f = 1; f < frames.size(); ++f) EXPECT_GT(r.timing[f].first_output, r.timing[f - 1].last_output);
}

TEST(Sequence, FramesOfDifferentSizesTimeMultiplexed) {
  tb::SimOptions options;
  options.config = simtest::pipeline(5, 32, 8, 400);
  const std::vector<std::pair<int, int>> sizes{{201, 41}, {37, 7}, {120, 23}};
  std::vector<tb::Frame> frames;
  std::uint32_t seed = 3;
  for (auto [w, h] : sizes) frames.push_back(simtest::makeFrame(simtest::SceneKind::kNoise, w, h, seed++, options.config.sad));
  const tb::SimResult r = tb::runSimulation(options, frames);
  simtest::expectVerified(r);
}

TEST(Trace, VcdHoldsPortsAndInternals) {
  tb::SimOptions options;
  options.config = simtest::pipeline(5, 16, 4);
  options.vcd_path = ::testing::TempDir() + "/stereo_trace_test.vcd";
  options.vcd_cycles = 3000;
  std::vector<tb::Frame> frames{simtest::makeFrame(simtest::SceneKind::kNoise, 60, 30, 1, options.config.sad)};
  const tb::SimResult r = tb::runSimulation(options, frames);
  simtest::expectVerified(r);
  std::ifstream in(options.vcd_path);
  ASSERT_TRUE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  const std::string vcd = text.str();
  // Hierarchical names become VCD scopes: look for each variable's declaration.
  for (const char* name : {"left_valid", "left_ready", "disp_data", "disp_invalid", "ram_read_address",
                           "ram_write_address", "running_disparity", "state", "flush_remaining", "row", "column"})
    EXPECT_TRUE(std::regex_search(vcd, std::regex(std::string("\\$var wire +[0-9]+ +[^ ]+ +") + name + "( \\[[0-9:]+\\])? +\\$end")))
        << name;
  // Tracing stopped at vcd_cycles although the run went on: the last time stamp (1 ns units, 20 ns cycles at
  // 50 MHz) is no later than that.
  const std::size_t last = vcd.rfind("\n#");
  ASSERT_NE(last, std::string::npos);
  EXPECT_LE(std::stoll(vcd.substr(last + 2)), options.vcd_cycles * 20);
  EXPECT_GT(r.simulated_cycles, options.vcd_cycles);
}

}  // namespace
