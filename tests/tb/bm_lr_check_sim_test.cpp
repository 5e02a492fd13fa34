// The OpenCV mode's left-right check (disp12MaxDiff, BmLrCheck) in the whole SystemC pipeline: small frames with
// N = 0, 1 and 2, P = D and P < D, odd sizes, input gaps and output stalls. Every code (FILTERED included) equals
// the golden model's with the valid region's votes (the scoreboard), and differs from cv::StereoBM exactly at the
// pixels where the golden model's answer with OpenCV's votes (the border columns' included) differs from that;
// the timing equals the formulas. The scoreboard is seen failing on a deliberately wrong tolerance.
#include <gtest/gtest.h>

#include <sstream>

#include "golden/bm.hpp"
#include "golden/opencv_bm.hpp"
#include "sim_support.hpp"

namespace {

struct LrPoint {
  int window, disparities, units, max_diff, width, height;
  double gaps;  // input gap and output stall probability
  std::uint32_t seed;
};

std::string name(const LrPoint& p) {
  std::ostringstream s;
  s << "w" << p.window << "_d" << p.disparities << "_p" << p.units << "_n" << p.max_diff << "_" << p.width << "x"
    << p.height << (p.gaps > 0 ? "_gaps" : "");
  return s.str();
}

stereo::PipelineConfig lrConfig(const LrPoint& p, int max_diff) {
  stereo::PipelineConfig c = simtest::pipeline(p.window, p.disparities, p.units, 256);
  c.mode = stereo::Mode::kOpenCvBm;
  c.bm.texture_threshold = 0;
  c.bm.uniqueness_ratio = 0;
  c.bm.disp12_max_diff = max_diff;
  return c;
}

class BmLrCheckSim : public ::testing::TestWithParam<LrPoint> {};

TEST_P(BmLrCheckSim, EqualsGoldenAndStereoBmOutsideTheBorderVotes) {
  const LrPoint& p = GetParam();
  tb::SimOptions options;
  options.config = lrConfig(p, p.max_diff);
  options.seed = p.seed;
  options.input_gap_probability = options.output_stall_probability = p.gaps;
  const stereo::BmConfig bm = options.config.bmConfig();
  const auto [left, right] =
      simtest::makePair(simtest::SceneKind::kSynthetic, p.width, p.height, p.seed, p.disparities);
  const stereo::DisparityMap expected = golden::computeBm(left, right, bm, golden::BmVoters::kValidRegion);
  const stereo::DisparityMap swapped = golden::computeBm(right, left, bm, golden::BmVoters::kValidRegion);
  std::vector<tb::Frame> frames{tb::Frame{left, right, expected}, tb::Frame{right, left, swapped}};
  const tb::SimResult r = tb::runSimulation(options, frames);
  simtest::expectVerified(r);
  EXPECT_EQ(r.compared_pixels, 2LL * p.width * p.height);
  if (p.gaps == 0) simtest::expectTimingFormulas(r, options.config, p.width, p.height);

  // The check does something here: it rejects pixels the map without it keeps.
  stereo::BmConfig off = bm;
  off.disp12_max_diff = -1;
  EXPECT_LT(cv::countNonZero(expected.valid), cv::countNonZero(golden::computeBm(left, right, off).valid));
  // Against cv::StereoBM: different exactly where the border columns' votes decide.
  const golden::BmResult opencv = golden::runStereoBM(left, right, golden::toBmParams(bm));
  const cv::Mat1b border = stereo::DisparityMap::differences(golden::computeBm(left, right, bm), expected);
  EXPECT_EQ(cv::countNonZero(stereo::DisparityMap::differences(r.outputs[0], opencv.map) != border), 0);
  // Those pixels are few (a small share of the valid region).
  EXPECT_LE(cv::countNonZero(border), cv::countNonZero(opencv.map.valid) / 10 + 1);
}

INSTANTIATE_TEST_SUITE_P(Grid, BmLrCheckSim,
                         ::testing::Values(LrPoint{5, 16, 16, 0, 61, 23, 0.0, 3}, LrPoint{7, 16, 4, 1, 57, 21, 0.3, 5},
                                           LrPoint{9, 32, 8, 2, 75, 19, 0.0, 7}, LrPoint{5, 32, 32, 0, 67, 17, 0.25, 9},
                                           LrPoint{11, 16, 16, 1, 53, 26, 0.0, 11}),
                         [](const ::testing::TestParamInfo<LrPoint>& info) { return name(info.param); });

// The scoreboard fires when the hardware's tolerance is not the reference's: the DUT runs N = 2, the golden maps
// are made with N = 0.
TEST(BmLrCheckSim, ScoreboardFailsOnAWrongTolerance) {
  const LrPoint p{5, 16, 16, 2, 61, 23, 0.0, 3};
  tb::SimOptions options;
  options.config = lrConfig(p, 2);
  const stereo::BmConfig wrong = lrConfig(p, 0).bmConfig();
  const auto [left, right] =
      simtest::makePair(simtest::SceneKind::kSynthetic, p.width, p.height, p.seed, p.disparities);
  const stereo::DisparityMap wrong_map = golden::computeBm(left, right, wrong, golden::BmVoters::kValidRegion);
  const stereo::DisparityMap right_map =
      golden::computeBm(left, right, options.config.bmConfig(), golden::BmVoters::kValidRegion);
  ASSERT_GT(cv::countNonZero(stereo::DisparityMap::differences(wrong_map, right_map)), 0);
  std::vector<tb::Frame> frames{tb::Frame{left, right, wrong_map}};
  const tb::SimResult r = tb::runSimulation(options, frames);
  EXPECT_GT(r.validity_mismatches, 0);
  EXPECT_FALSE(r.passed());
}

}  // namespace
