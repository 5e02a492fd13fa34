// The SystemC model with SGM aggregation (SgmAggregation between the SadArray and the WtaTree) against the golden
// model (golden::match through golden::computeSad) at every pixel, with the timing formulas of rtl/timing.hpp
// measured (the latency includes SgmAggregation::latency). Covered: each path alone, all four, two pairs; P = D and
// P < D; SAD and census; windows 1 (margin 0, every pixel in V) and 3; D = 1; odd sizes; with the left-right check
// and the median; frames of different sizes back to back (a wider frame after a narrower one meets the narrower
// frame's words in the row memories); input gaps, output stalls (also a sink slower than the pipeline) and a
// mid-frame reset; and the scoreboard seen failing on a model whose penalty differs from the reference's. One
// simulation per test process; small frames.
#include <gtest/gtest.h>

#include "golden/sad.hpp"
#include "matching_report.hpp"
#include "sim_support.hpp"

namespace {

struct Sgm {
  unsigned paths = stereo::sgm_path::kAll;
  bool census = false;
  int census_window = 3;
  int lr = stereo::SadConfig::kOff;
  bool median = false;
  int p1 = 6;
  int p2 = 40;
};

stereo::PipelineConfig configOf(int w, int d, int p, const Sgm& s) {
  stereo::PipelineConfig c = simtest::pipeline(w, d, p, 64);
  c.sad.aggregation = stereo::Aggregation::kSgm;
  c.sad.sgm_paths = s.paths;
  c.sad.sgm_p1 = s.p1;
  c.sad.sgm_p2 = s.p2;
  c.sad.cost = s.census ? stereo::CostFunction::kCensus : stereo::CostFunction::kSad;
  c.sad.census_window = s.census_window;
  c.sad.lr_check = s.lr;
  c.sad.median = s.median ? stereo::SadConfig::kMedianSize : stereo::SadConfig::kOff;
  c.validate();
  return c;
}

using simtest::framesOf;

// Two frames back to back, no gaps or stalls: bit-exact, every timing formula measured, and the aggregation seen
// changing the map (so the run did not pass through a path set that adds nothing).
void runTimed(const stereo::PipelineConfig& c, int width, int height, std::uint32_t seed) {
  const std::vector<tb::Frame> frames = simtest::expectBackToBackFrames(c, width, height, seed);
  if (c.sad.disparities > 1) {
    stereo::SadConfig box = c.sad;
    box.aggregation = stereo::Aggregation::kBox;
    box.window = std::max(box.window, stereo::Limits::kMinWindow);
    const golden::MatchResult s = golden::match(frames[0].left, frames[0].right, c.sad);
    const golden::MatchResult b = golden::match(frames[0].left, frames[0].right, box);
    long long validity = 0;
    const long long differ = stereo::DisparityMap::mismatches(s.map, b.map, &validity);
    EXPECT_GT(differ - validity, 0) << "SGM changed no disparity: a weak test";
  }
}

using stereo::sgm_path::kLeft;
using stereo::sgm_path::kTop;
using stereo::sgm_path::kTopLeft;
using stereo::sgm_path::kTopRight;

TEST(SgmSim, LeftAloneCensusFullyParallelOddSize) { runTimed(configOf(3, 8, 8, Sgm{kLeft, true}), 37, 15, 1); }

TEST(SgmSim, TopLeftAloneSadTimeMultiplexed) { runTimed(configOf(3, 8, 2, Sgm{kTopLeft}), 30, 14, 2); }

TEST(SgmSim, TopAloneWindowOneMarginZero) { runTimed(configOf(1, 4, 4, Sgm{kTop}), 21, 9, 3); }

TEST(SgmSim, TopRightAloneLeftSadTimeMultiplexed) { runTimed(configOf(3, 8, 4, Sgm{kTopRight}), 29, 13, 8); }

// D = 1 at margin 0: V is the whole frame, so column 0 takes T from the row above (the row memory's read after a
// row's last column wraps to column 0).
TEST(SgmSim, TopAndTopRightOneDisparityMarginZero) { runTimed(configOf(1, 1, 1, Sgm{kTop | kTopRight}), 13, 9, 4); }

TEST(SgmSim, AllPathsCensusCheckMedianFullyParallel) {
  runTimed(configOf(3, 16, 16, Sgm{stereo::sgm_path::kAll, true, 5, 1, true, 16, 128}), 45, 21, 5);
}

TEST(SgmSim, LeftAndTopSadMedianTimeMultiplexed) {
  runTimed(configOf(3, 16, 4, Sgm{kLeft | kTop, false, 3, stereo::SadConfig::kOff, true}), 41, 17, 6);
}

TEST(SgmSim, DiagonalsCensusWindowOneCheckZeroTimeMultiplexed) {
  runTimed(configOf(1, 8, 4, Sgm{kTopLeft | kTopRight, true, 3, 0, false}), 33, 13, 7);
}

TEST(SgmSim, FramesOfDifferentSizesAllPaths) {
  tb::SimOptions options;
  options.config = configOf(3, 8, 4, Sgm{stereo::sgm_path::kAll, true, 3, 1, true});
  const std::vector<std::pair<int, int>> sizes{{40, 16}, {27, 11}, {52, 13}};
  const std::vector<tb::Frame> frames = framesOf(options.config.sad, sizes, 20);
  const tb::SimResult r = tb::runSimulation(options, frames);
  simtest::expectVerified(r);
  long long pixels = 0;
  for (auto [w, h] : sizes) pixels += static_cast<long long>(w) * h;
  EXPECT_EQ(r.compared_pixels, pixels);
}

TEST(SgmSim, GapsStallsAndResetAllPaths) {
  tb::SimOptions options;
  options.config = configOf(3, 8, 2, Sgm{stereo::sgm_path::kAll, true, 3, 1, false});
  options.input_gap_probability = 0.25;
  options.output_stall_probability = 0.25;
  options.reset_at_cycle = 2500;
  options.seed = 9;
  const std::vector<tb::Frame> frames = framesOf(options.config.sad, {{30, 14}, {30, 14}, {30, 14}}, 40);
  const tb::SimResult r = tb::runSimulation(options, frames);
  simtest::expectVerified(r);
  EXPECT_GE(r.abandonedFrames(), 1);
  EXPECT_LT(r.firstCompleteFrame(), frames.size());
}

TEST(SgmSim, SinkSlowerThanThePipelineKeepsEachPixelsGroupsTogether) {
  // The sink takes a beat on 15 % of the cycles, the pipeline offers one per D / P = 4: the credits run out, and an
  // emitting pixel must wait before its first group (not between its groups, where its sums would leave early).
  tb::SimOptions options;
  options.config = configOf(3, 8, 2, Sgm{stereo::sgm_path::kAll, false, 3, 1, false});
  options.output_stall_probability = 0.85;
  options.seed = 11;
  const std::vector<tb::Frame> frames = framesOf(options.config.sad, {{24, 10}, {24, 10}}, 60);
  const tb::SimResult r = tb::runSimulation(options, frames);
  simtest::expectVerified(r);
  EXPECT_EQ(r.compared_pixels, 2LL * 24 * 10);
}

TEST(SgmSim, ScoreboardSeesADifferentPenalty) {
  // The scoreboard is only trusted once seen failing: the model with P2 = 40 against the reference with P2 = 20.
  tb::SimOptions options;
  options.config = configOf(3, 8, 8, Sgm{});
  stereo::SadConfig other = options.config.sad;
  other.sgm_p2 = 20;
  const std::vector<tb::Frame> frames = framesOf(other, {{30, 14}}, 8);
  const tb::SimResult r = tb::runSimulation(options, frames);
  EXPECT_GT(r.golden_mismatches, 0);
  EXPECT_FALSE(r.passed());
}

}  // namespace
