// The SystemC model with the matching stages (census cost, left-right check, 3 x 3 median) against the golden model
// (golden::match through golden::computeSad) at every pixel, with the timing formulas of rtl/timing.hpp measured.
// A covering subset of {sad, census} x {no check, N = 0, N = 1} x {no median, median}, with P = D and P < D, odd and
// even sizes: each stage on and off with each cost, both unit counts, both parities; back-to-back frames (steady
// state), frames of different sizes, gaps, stalls and a reset, and the largest census window (80-bit vectors).
// One simulation per test process; small frames (the CI budget).
#include <gtest/gtest.h>

#include "golden/sad.hpp"
#include "matching_report.hpp"
#include "sim_support.hpp"

namespace {

struct Stages {
  bool census = false;
  int census_window = 5;
  int lr = stereo::SadConfig::kOff;
  bool median = false;
};

stereo::PipelineConfig configOf(int w, int d, int p, const Stages& s, int max_width = 128) {
  stereo::PipelineConfig c = simtest::pipeline(w, d, p, max_width);
  c.sad.cost = s.census ? stereo::CostFunction::kCensus : stereo::CostFunction::kSad;
  c.sad.census_window = s.census_window;
  c.sad.lr_check = s.lr;
  c.sad.median = s.median ? stereo::SadConfig::kMedianSize : stereo::SadConfig::kOff;
  c.validate();
  return c;
}

using simtest::framesOf;

// Back to back, no gaps or stalls: bit-exact and every timing formula measured.
void runTimed(const stereo::PipelineConfig& c, int width, int height, std::uint32_t seed) {
  tb::SimResult r;
  const std::vector<tb::Frame> frames = simtest::expectBackToBackFrames(c, width, height, seed, &r);
  // The check and the median change the map: the run must not have passed trivially through plain SAD.
  if (c.sad.lrCheck()) {
    const golden::MatchResult g = golden::match(frames[0].left, frames[0].right, c.sad);
    EXPECT_GT(g.lr_rejected, 0) << "the check rejected nothing: a weak test";
    EXPECT_DOUBLE_EQ(tb::lrRejectedFraction(r.outputs[0], c.sad), g.lrRejectedFraction());
  }
}

TEST(MatchingSim, CensusFullyParallelOddSize) {
  runTimed(configOf(5, 16, 16, Stages{true, 5}), 61, 29, 1);
}

TEST(MatchingSim, CensusCheckOneMedianTimeMultiplexedEvenSize) {
  runTimed(configOf(5, 16, 4, Stages{true, 3, 1, true}), 64, 32, 2);
}

TEST(MatchingSim, SadCheckZeroFullyParallelOddSize) {
  runTimed(configOf(5, 16, 16, Stages{false, 5, 0, false}), 55, 27, 3);
}

TEST(MatchingSim, SadMedianTimeMultiplexedEvenSize) {
  runTimed(configOf(3, 8, 2, Stages{false, 5, stereo::SadConfig::kOff, true}), 40, 24, 4);
}

TEST(MatchingSim, CensusCheckZeroMedianFullyParallelOddSize) {
  runTimed(configOf(3, 16, 16, Stages{true, 5, 0, true}), 57, 25, 5);
}

TEST(MatchingSim, SadCheckOneTimeMultiplexed) {
  runTimed(configOf(5, 16, 8, Stages{false, 5, 1, false}), 48, 26, 6);
}

TEST(MatchingSim, CensusWindowNineUsesAllEightyBits) {
  runTimed(configOf(3, 8, 8, Stages{true, 9, 1, false}), 41, 27, 7);
}

// The SAD array's census column costs take windows 1, 3, 5, 7 and 9 through code built for each, any other
// window through a general loop: one of each kind that the tests above leave out.
TEST(MatchingSim, CensusWindowSevenFullyParallel) {
  runTimed(configOf(7, 8, 8, Stages{true, 3}), 30, 13, 8);
}

TEST(MatchingSim, CensusWindowElevenTimeMultiplexed) {
  runTimed(configOf(11, 8, 4, Stages{true, 3}), 34, 17, 9);
}

TEST(MatchingSim, FramesOfDifferentSizesWithCheckAndMedian) {
  // The flush of each frame runs alone, then the next (narrower or wider) frame starts: the median's line buffer
  // and the check's registers carry the previous frame's last pixels, which must never reach a valid output.
  tb::SimOptions options;
  options.config = configOf(5, 16, 8, Stages{true, 3, 1, true});
  const std::vector<std::pair<int, int>> sizes{{90, 30}, {41, 17}, {70, 23}};
  const std::vector<tb::Frame> frames = framesOf(options.config.sad, sizes, 20, simtest::SceneKind::kNoise);
  const tb::SimResult r = tb::runSimulation(options, frames);
  simtest::expectVerified(r);
  long long pixels = 0;
  for (auto [w, h] : sizes) pixels += static_cast<long long>(w) * h;
  EXPECT_EQ(r.compared_pixels, pixels);
}

TEST(MatchingSim, GapsStallsAndResetWithEveryStage) {
  tb::SimOptions options;
  options.config = configOf(3, 8, 4, Stages{true, 5, 1, true});
  options.input_gap_probability = 0.25;
  options.output_stall_probability = 0.25;
  options.reset_at_cycle = 2000;
  options.seed = 5;
  const std::vector<tb::Frame> frames = framesOf(options.config.sad, {{44, 20}, {44, 20}, {44, 20}}, 40);
  const tb::SimResult r = tb::runSimulation(options, frames);
  simtest::expectVerified(r);
  EXPECT_GE(r.abandonedFrames(), 1);
  EXPECT_LT(r.firstCompleteFrame(), frames.size());
}

TEST(MatchingSim, ScoreboardSeesACheckThatIsOff) {
  // The scoreboard is only trusted once seen failing: the model with the check expected against the golden map
  // without it must mismatch (the rejected pixels), and the other way round for the median.
  tb::SimOptions options;
  options.config = configOf(5, 16, 16, Stages{true, 5, 0, true});
  stereo::SadConfig no_check = options.config.sad;
  no_check.lr_check = stereo::SadConfig::kOff;
  std::vector<tb::Frame> frames = framesOf(no_check, {{57, 25}}, 8);
  const tb::SimResult r = tb::runSimulation(options, frames);
  EXPECT_GT(r.validity_mismatches, 0);
  EXPECT_FALSE(r.passed());
}

}  // namespace
