// Accuracy of the golden model on real Middlebury pairs (../shared/middlebury), against the figures measured for
// plain SAD on raw grey in docs/stereobm_behaviour.md; cv::StereoBM's figure is recorded beside it. Skips when
// the shared folder is absent.
#include <chrono>
#include <iostream>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "golden/opencv_bm.hpp"
#include "golden/sad.hpp"
#include "stereo/ground_truth.hpp"
#include "stereo/image_io.hpp"
#include "stereo/metrics.hpp"
#include "stereo/scenes.hpp"

namespace {


struct Expected {
  const char* scene;
  double bad1_percent;  // plain SAD on raw grey, w = 9, D = 64, GT pixels in the valid region, occluded included
};

void PrintTo(const Expected& e, std::ostream* os) { *os << e.scene << " (bad1 " << e.bad1_percent << " %)"; }

class GoldenMiddlebury : public ::testing::TestWithParam<Expected> {};

TEST_P(GoldenMiddlebury, Bad1WithinOnePointOfTheReference) {
  const Expected e = GetParam();
  if (!stereo::findSharedMiddlebury()) GTEST_SKIP() << "no shared Middlebury folder";
  const std::optional<stereo::Scene> scene = stereo::findSharedScene(e.scene);
  ASSERT_TRUE(scene) << e.scene << " is not in scenes.tsv";

  const cv::Mat1b left = stereo::loadGray(scene->left), right = stereo::loadGray(scene->right);
  const stereo::GroundTruth truth = stereo::loadGroundTruth(scene->gt, scene->gt_scale);
  const stereo::SadConfig config{9, 64};

  const auto start = std::chrono::steady_clock::now();
  const stereo::DisparityMap map = golden::computeSad(left, right, config);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const cv::Mat1b region = golden::validRegion(left.size(), config);
  const stereo::Metrics m = stereo::evaluate(map.toFloat(), map.valid, truth, region);
  std::cout << e.scene << " golden w9 D64: bad1 " << 100.0 * m.bad1 << " % over " << m.evaluated_pixels
            << " pixels (coverage " << 100.0 * m.coverage << " %), compute " << seconds << " s\n";
  RecordProperty("bad1_percent", std::to_string(100.0 * m.bad1));
  RecordProperty("compute_seconds", std::to_string(seconds));

  EXPECT_DOUBLE_EQ(m.coverage, 1.0);  // the golden model produces every pixel of its valid region
  EXPECT_NEAR(100.0 * m.bad1, e.bad1_percent, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Scenes, GoldenMiddlebury, ::testing::Values(Expected{"teddy", 25.0}, Expected{"cones", 19.0}),
                         [](const ::testing::TestParamInfo<Expected>& info) { return std::string(info.param.scene); });

// For the record: cv::StereoBM (fromSad defaults: XSOBEL prefilter, texture 10, uniqueness 15) on teddy. Its
// prefilter makes it clearly more accurate than raw SAD (docs/stereobm_behaviour.md).
TEST(OpenCvMiddlebury, TeddyStereoBMBeatsRawSad) {
  if (!stereo::findSharedMiddlebury()) GTEST_SKIP() << "no shared Middlebury folder";
  const std::optional<stereo::Scene> scene = stereo::findSharedScene("teddy");
  ASSERT_TRUE(scene);

  const cv::Mat1b left = stereo::loadGray(scene->left), right = stereo::loadGray(scene->right);
  const stereo::GroundTruth truth = stereo::loadGroundTruth(scene->gt, scene->gt_scale);
  const stereo::SadConfig config{9, 64};
  const golden::BmParams params = golden::BmParams::fromSad(config);
  const golden::BmResult bm = golden::runStereoBM(left, right, params);

  const cv::Mat1b region = golden::validRegion(left.size(), config);
  const stereo::Metrics m = stereo::evaluate(bm.map.toFloat(), bm.map.valid, truth, region);
  const stereo::Metrics raw = stereo::evaluate(golden::computeSad(left, right, config).toFloat(),
                                               golden::validRegion(left.size(), config), truth, region);
  std::cout << "teddy cv::StereoBM " << params.describe() << ": bad1 " << 100.0 * m.bad1 << " % over "
            << m.evaluated_pixels << " pixels (coverage " << 100.0 * m.coverage << " %), compute " << bm.seconds
            << " s\n";
  RecordProperty("bad1_percent", std::to_string(100.0 * m.bad1));
  RecordProperty("compute_seconds", std::to_string(bm.seconds));

  EXPECT_EQ(cv::countNonZero(bm.map.valid & ~region), 0);
  EXPECT_GT(m.coverage, 0.5);
  EXPECT_LT(m.bad1, raw.bad1);
}

}  // namespace
