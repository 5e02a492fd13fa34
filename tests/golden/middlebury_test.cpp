// Accuracy of the golden model on real Middlebury pairs (../shared/middlebury), against the figures measured for
// plain SAD on raw grey in docs/stereobm_behaviour.md; cv::StereoBM's figure is recorded beside it. Skips when
// the shared folder is absent. cv::StereoSGBM's output conventions are checked on a real pair too.
#include <chrono>
#include <iostream>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "golden/opencv_bm.hpp"
#include "golden/opencv_sgbm.hpp"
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

// cv::StereoSGBM (the runner's defaults) on teddy and cones, every mode: on a real pair the only negative code is
// the no-output code -16 and it is exactly the invalid pixels; the columns before numDisparities are invalid and
// nothing else is by position (the first and last rows and the last column carry disparities); and its semi-global
// smoothing beats raw SAD's bad1 by far (teddy: 11.9 % against 25 %, all ground-truth pixels, MODE_SGBM).
TEST(OpenCvMiddlebury, StereoSGBMOutputConventionsAndAccuracy) {
  if (!stereo::findSharedMiddlebury()) GTEST_SKIP() << "no shared Middlebury folder";
  for (const char* name : {"teddy", "cones"}) {
    const std::optional<stereo::Scene> scene = stereo::findSharedScene(name);
    ASSERT_TRUE(scene) << name;
    const cv::Mat1b left = stereo::loadGray(scene->left), right = stereo::loadGray(scene->right);
    const stereo::GroundTruth truth = stereo::loadGroundTruth(scene->gt, scene->gt_scale);
    const stereo::SadConfig config{9, 64};
    const stereo::Metrics raw = stereo::score(golden::computeSad(left, right, config), truth).all;
    for (const golden::SgbmMode mode :
         {golden::SgbmMode::kSgbm, golden::SgbmMode::kHH, golden::SgbmMode::kSgbm3Way, golden::SgbmMode::kHH4}) {
      golden::SgbmParams params = golden::SgbmParams::fromSad(config);
      params.mode = mode;
      const golden::SgbmResult sgbm = golden::runStereoSGBM(left, right, params);
      const std::string where = std::string(name) + " " + golden::sgbmModeName(mode);
      const cv::Mat1s& code = sgbm.map.value;
      EXPECT_EQ(cv::countNonZero(code < 0), cv::countNonZero(code == -16)) << where << ": another negative code";
      EXPECT_EQ(cv::countNonZero(sgbm.map.valid != (code != -16)), 0) << where;
      EXPECT_EQ(cv::countNonZero(sgbm.map.valid.colRange(0, params.num_disparities)), 0) << where;
      for (const cv::Mat1b& edge : {sgbm.map.valid.row(0), sgbm.map.valid.row(left.rows - 1),
                                    sgbm.map.valid.col(left.cols - 1)})
        EXPECT_GT(cv::countNonZero(edge), 0) << where << ": an image edge without any disparity";
      const stereo::Metrics m = stereo::score(sgbm.map, truth).all;
      std::cout << where << " cv::StereoSGBM " << params.describe() << ": bad1 " << 100.0 * m.bad1
                << " % (coverage " << 100.0 * m.coverage << " %), raw SAD w9 " << 100.0 * raw.bad1 << " %, compute "
                << sgbm.seconds << " s\n";
      EXPECT_GT(m.coverage, 0.75) << where;
      EXPECT_LT(m.bad1, 0.6 * raw.bad1) << where;
    }
  }
}

}  // namespace
