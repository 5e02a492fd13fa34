// Frames in sequence: back-to-back frames of one size (no bubble between them, steady state as documented),
// frames of different sizes one after another (the flush of a wide frame overlapping a narrow one), a long
// sequence streamed frame by frame with bounded memory, and the VCD trace.
#include <gtest/gtest.h>

#include <algorithm>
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

// A generated sequence that makes each frame only when the run asks for it, and records how many frames were
// loaded but not yet handed back at each request: what the run holds.
class GeneratedSequence : public tb::FrameSequence {
 public:
  GeneratedSequence(std::size_t frames, const stereo::SadConfig& sad) : frames_(frames), sad_(sad) {}
  std::size_t count() const override { return frames_; }
  cv::Size frameSize(std::size_t) const override { return {96, 24}; }
  tb::Frame load(std::size_t i) override {
    EXPECT_EQ(i, loaded_) << "frames are loaded once each, in order";
    ++loaded_;
    outstanding_.push_back(loaded_ - handed_back_);
    return simtest::makeFrame(simtest::SceneKind::kSynthetic, 96, 24, 100 + static_cast<std::uint32_t>(i), sad_);
  }
  void handedBack() { ++handed_back_; }
  std::size_t loaded() const { return loaded_; }
  // Frames held (loaded, not handed back) just after each load.
  const std::vector<std::size_t>& outstanding() const { return outstanding_; }

 private:
  std::size_t frames_;
  stereo::SadConfig sad_;
  std::size_t loaded_ = 0, handed_back_ = 0;
  std::vector<std::size_t> outstanding_;
};

TEST(Sequence, StreamsFrameByFrameWithBoundedMemory) {
  tb::SimOptions options;
  options.config = simtest::pipeline(5, 16, 16, 96);
  constexpr std::size_t kFrames = 24;
  GeneratedSequence sequence(kFrames, options.config.sad);
  std::vector<std::size_t> seen;
  const tb::SimResult r = tb::runSimulation(options, sequence, [&](const tb::FrameOutcome& f) {
    seen.push_back(f.index);
    // Per frame: every beat checked, none wrong, and the output equal to the frame's golden map at every pixel.
    EXPECT_FALSE(f.abandoned);
    EXPECT_EQ(f.compared_pixels, 96 * 24) << "frame " << f.index;
    EXPECT_EQ(f.value_mismatches, 0) << "frame " << f.index;
    EXPECT_EQ(f.validity_mismatches, 0) << "frame " << f.index;
    EXPECT_EQ(stereo::DisparityMap::mismatches(*f.output, f.frame->expected), 0) << "frame " << f.index;
    EXPECT_EQ(f.timing.width, 96);
    EXPECT_GE(f.timing.latency_min, 0);
    sequence.handedBack();
  });
  simtest::expectVerified(r);
  EXPECT_EQ(r.compared_pixels, static_cast<long long>(kFrames) * 96 * 24);
  EXPECT_TRUE(r.outputs.empty()) << "a streamed run keeps no outputs";
  ASSERT_EQ(seen.size(), kFrames);
  for (std::size_t f = 0; f < kFrames; ++f) EXPECT_EQ(seen[f], f);
  ASSERT_EQ(sequence.loaded(), kFrames);
  // The run holds the frame leaving, the frame entering and the one loaded ahead of it: never more, and no more at
  // the end of the sequence than at its start.
  const std::vector<std::size_t>& held = sequence.outstanding();
  EXPECT_LE(*std::max_element(held.begin(), held.end()), 3u);
  EXPECT_LE(r.peak_frames_held, 3u);
  EXPECT_EQ(*std::max_element(held.begin() + kFrames / 2, held.end()),
            *std::max_element(held.begin(), held.begin() + kFrames / 2));
  // Back to back as one run: the steady state of a sequence of one size, as documented.
  simtest::expectTimingFormulas(r, options.config, 96, 24);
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
