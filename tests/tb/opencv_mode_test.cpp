// The OpenCV StereoBM-compatible mode in the SystemC model: every output code (FILTERED included) equal to the
// golden model and to cv::StereoBM itself, over the grid window {5, 7, 9, 21} x disparities {16, 64} x texture
// {0, 10} x uniqueness {0, 15} x prefilter cap {31, 63}, on odd and even heights, with P = D and P < D, on scenes
// and on random images built to tie; plus the sub-pixel arithmetic against the golden model's.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "golden/bm.hpp"
#include "golden/opencv_bm.hpp"
#include "sim_support.hpp"
#include "subpixel_unit.hpp"

namespace {

struct BmPoint {
  int window, disparities, texture, uniqueness, cap, units, height;
  simtest::SceneKind scene;
};

std::string name(const BmPoint& p) {
  std::ostringstream s;
  s << "w" << p.window << "_d" << p.disparities << "_t" << p.texture << "_u" << p.uniqueness << "_cap" << p.cap
    << "_p" << p.units << "_h" << p.height
    << (p.scene == simtest::SceneKind::kNoise ? "_ties" : p.scene == simtest::SceneKind::kStripes ? "_stripes" : "");
  return s.str();
}

std::vector<BmPoint> grid() {
  std::vector<BmPoint> points;
  int i = 0;
  for (int w : {5, 7, 9, 21})
    for (int d : {16, 64})
      for (int t : {0, 10})
        for (int u : {0, 15})
          for (int cap : {31, 63}) {
            // Alternate odd and even heights, parallelism and scene kinds across the grid.
            const int units = (i % 3 == 0) ? d / 4 : d;
            const int height = (i % 2 == 0) ? 41 : 40;
            const simtest::SceneKind scene = (i % 4 == 1) ? simtest::SceneKind::kNoise : simtest::SceneKind::kSynthetic;
            points.push_back({w, d, t, u, cap, units, height, scene});
            ++i;
          }
  // Few grey levels make many costs tie; stripes tie at every fourth disparity.
  points.push_back({7, 16, 0, 0, 31, 4, 33, simtest::SceneKind::kStripes});
  points.push_back({9, 16, 10, 15, 31, 16, 32, simtest::SceneKind::kStripes});
  return points;
}

// Random image with only 3 grey levels: prefiltered values repeat, costs tie.
cv::Mat1b fewLevels(int width, int height, std::uint32_t seed) {
  std::mt19937 rng(seed);
  cv::Mat1b m(height, width);
  for (auto& v : m) v = static_cast<std::uint8_t>(80 * (rng() % 3));
  return m;
}

class OpenCvMode : public ::testing::TestWithParam<BmPoint> {};

TEST_P(OpenCvMode, EveryCodeEqualsGoldenAndStereoBM) {
  const BmPoint& p = GetParam();
  tb::SimOptions options;
  options.config = simtest::pipeline(p.window, p.disparities, p.units, 256);
  options.config.mode = stereo::Mode::kOpenCvBm;
  options.config.bm.texture_threshold = p.texture;
  options.config.bm.uniqueness_ratio = p.uniqueness;
  options.config.bm.prefilter_cap = p.cap;
  const stereo::BmConfig bm = options.config.bmConfig();
  const int width = p.disparities + p.window + 20;
  cv::Mat1b left, right;
  if (p.scene == simtest::SceneKind::kNoise) {
    left = fewLevels(width, p.height, 3);
    right = fewLevels(width, p.height, 4);
    left.colRange(6, width).copyTo(right.colRange(0, width - 6));  // mostly a shift of 6, ties everywhere
  } else {
    std::tie(left, right) = simtest::makePair(p.scene, width, p.height, 7, p.disparities);
  }
  const stereo::DisparityMap golden_map = golden::computeBm(left, right, bm);
  std::vector<tb::Frame> frames{tb::Frame{left, right, golden_map}, tb::Frame{right, left, golden::computeBm(right, left, bm)}};
  const tb::SimResult r = tb::runSimulation(options, frames);
  simtest::expectVerified(r);
  simtest::expectTimingFormulas(r, options.config, width, p.height);
  // The hardware's map against cv::StereoBM directly.
  const golden::BmResult opencv = golden::runStereoBM(left, right, golden::toBmParams(bm));
  long long validity = 0;
  EXPECT_EQ(stereo::DisparityMap::mismatches(r.outputs[0], opencv.map, &validity), 0);
  EXPECT_EQ(validity, 0);
  EXPECT_EQ(r.outputs[0].frac_bits, 4);
  if (p.scene == simtest::SceneKind::kStripes && p.uniqueness > 0) {
    // Periodic texture: the costs repeat every fourth disparity, so no winner is unique.
    EXPECT_EQ(cv::countNonZero(r.outputs[0].valid), 0);
  } else {
    EXPECT_GT(cv::countNonZero(r.outputs[0].valid), 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Grid, OpenCvMode, ::testing::ValuesIn(grid()),
                         [](const ::testing::TestParamInfo<BmPoint>& info) { return name(info.param); });

TEST(SubpixelArithmetic, EqualsGoldenOnEveryCostTriple) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200000; ++trial) {
    const std::uint32_t best = rng() % 5000;
    const std::uint32_t prev = best + rng() % (trial % 2 ? 40 : 5000);
    const std::uint32_t next = best + rng() % (trial % 3 ? 40 : 5000);
    const int frac = rtl::SubpixelUnit::fraction(prev, best, next);
    ASSERT_EQ(frac, golden::subpixelFraction(static_cast<int>(prev), static_cast<int>(best), static_cast<int>(next)));
    ASSERT_LE(std::abs(frac), 128);
    const int d = static_cast<int>(rng() % 255) + 1;
    ASSERT_EQ(rtl::SubpixelUnit::encode(d, frac), golden::encodeDisparity16(d, frac));
  }
}

}  // namespace
