// The SystemC model with the hole fill (HoleFill, the last block before DisparityOutput) against the golden model
// at every pixel, with the timing formulas of rtl/timing.hpp measured (the latency includes HoleFill::kLatency).
// Covered: after the left-right check (whose rejections it fills), the median and SGM; SAD and census (margins 1 to
// 3); P = D and P < D; the fill alone (the right margin and the bottom rows only); frames of different sizes back to
// back (the row memory holds the narrower frame's words); input gaps, output stalls and a mid-frame reset; and the
// scoreboard seen failing on a model that fills against a reference that does not. Small frames.
#include <gtest/gtest.h>

#include "golden/sad.hpp"
#include "sim_support.hpp"

namespace {

struct Fill {
  bool census = false;
  int lr = stereo::SadConfig::kOff;
  bool median = false;
  bool sgm = false;
};

stereo::PipelineConfig configOf(int w, int d, int p, const Fill& f) {
  stereo::PipelineConfig c = simtest::pipeline(w, d, p, 64);
  c.sad.cost = f.census ? stereo::CostFunction::kCensus : stereo::CostFunction::kSad;
  c.sad.census_window = 3;
  c.sad.lr_check = f.lr;
  c.sad.median = f.median ? stereo::SadConfig::kMedianSize : stereo::SadConfig::kOff;
  if (f.sgm) {
    c.sad.aggregation = stereo::Aggregation::kSgm;
    c.sad.sgm_p1 = 6;
    c.sad.sgm_p2 = 40;
  }
  c.sad.hole_fill = true;
  c.validate();
  return c;
}

// Two frames back to back: bit-exact, every timing formula measured, and the fill seen making pixels valid that
// the same definition without it leaves invalid (so the run checked the fill, not only the stages before it).
void runTimed(const stereo::PipelineConfig& c, int width, int height, std::uint32_t seed) {
  const std::vector<tb::Frame> frames = simtest::expectBackToBackFrames(c, width, height, seed);
  stereo::SadConfig off = c.sad;
  off.hole_fill = false;
  const golden::MatchResult with = golden::match(frames[0].left, frames[0].right, c.sad);
  const golden::MatchResult without = golden::match(frames[0].left, frames[0].right, off);
  EXPECT_GT(cv::countNonZero(with.map.valid) - cv::countNonZero(without.map.valid), 0) << "nothing was filled";
}

TEST(HoleFillSim, AfterTheCheckSadFullyParallel) { runTimed(configOf(3, 8, 8, Fill{false, 0}), 37, 15, 1); }

TEST(HoleFillSim, AfterTheCheckAndTheMedianCensusTimeMultiplexed) {
  runTimed(configOf(3, 16, 4, Fill{true, 1, true}), 45, 17, 2);
}

TEST(HoleFillSim, AfterSgmCensusCheckTimeMultiplexed) { runTimed(configOf(3, 8, 2, Fill{true, 1, false, true}), 33, 14, 3); }

TEST(HoleFillSim, AloneFillsTheRightMarginAndTheBottomRows) { runTimed(configOf(5, 8, 8, Fill{}), 29, 13, 4); }

tb::SimOptions gapsAndStalls() {
  tb::SimOptions options;
  options.config = configOf(3, 8, 4, Fill{true, 0, true, true});
  options.input_gap_probability = 0.25;
  options.output_stall_probability = 0.25;
  options.seed = 9;
  return options;
}

const std::vector<std::pair<int, int>> kSizes{{40, 16}, {27, 11}, {52, 13}};

TEST(HoleFillSim, FramesOfDifferentSizesGapsAndStalls) {
  const tb::SimOptions options = gapsAndStalls();
  const std::vector<std::pair<int, int>>& sizes = kSizes;
  const std::vector<tb::Frame> frames = simtest::framesOf(options.config.sad, sizes, 20);
  const tb::SimResult r = tb::runSimulation(options, frames);
  simtest::expectVerified(r);
  long long pixels = 0;
  for (auto [w, h] : sizes) pixels += static_cast<long long>(w) * h;
  EXPECT_EQ(r.compared_pixels, pixels);
}

TEST(HoleFillSim, ResetMidFrameThenTheNextFramesMatch) {
  // A reset in the middle of the first frame: that frame is abandoned, the later ones still match at every pixel.
  tb::SimOptions reset = gapsAndStalls();
  reset.reset_at_cycle = 1500;
  const std::vector<tb::Frame> frames = simtest::framesOf(reset.config.sad, kSizes, 20);
  const tb::SimResult rr = tb::runSimulation(reset, frames);
  simtest::expectVerified(rr);
  EXPECT_GE(rr.abandonedFrames(), 1);
}

TEST(HoleFillSim, ScoreboardSeesAFillTheReferenceDoesNotHave) {
  // The scoreboard is only trusted once seen failing: the model fills, the reference's definition does not.
  tb::SimOptions options;
  options.config = configOf(3, 8, 8, Fill{false, 0});
  stereo::SadConfig other = options.config.sad;
  other.hole_fill = false;
  const std::vector<tb::Frame> frames = simtest::framesOf(other, {{30, 14}}, 8);
  const tb::SimResult r = tb::runSimulation(options, frames);
  EXPECT_GT(r.validity_mismatches, 0);
  EXPECT_FALSE(r.passed());
}

}  // namespace
