// Unit tests of the cv::StereoSGBM runner: its defaults and one-line description, that every parameter reaches
// OpenCV (changing it changes the map of a small generated scene), the output conversion (the "no output" code
// (minDisparity - 1) x 16 -> invalid, 4 fractional bits, columns before numDisparities invalid), accuracy on a
// known shift, and the parameters refused instead of being silently changed by OpenCV.
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core/utility.hpp>

#include "generator/scene_generator.hpp"
#include "golden/opencv_sgbm.hpp"
#include "stereo/config.hpp"
#include "stereo/errors.hpp"
#include "test_images.hpp"

namespace {

using golden::SgbmMode;
using golden::SgbmParams;

scenegen::Scene smallScene() {
  scenegen::Params params;
  params.width = 120;
  params.height = 57;
  params.max_disparity = 28;
  params.seed = 3;
  return scenegen::generate(params);
}

TEST(SgbmParams, DefaultsAndDescription) {
  struct Map {
    int disparities, num_disparities;
  };
  for (const Map& m : {Map{1, 16}, Map{16, 16}, Map{17, 32}, Map{64, 64}, Map{65, 80}})
    EXPECT_EQ(SgbmParams::fromSad({9, m.disparities}).num_disparities, m.num_disparities) << m.disparities;
  const SgbmParams p = SgbmParams::fromSad({9, 64});
  EXPECT_EQ(p.block_size, 5);
  EXPECT_EQ(p.p1, 8 * 25);
  EXPECT_EQ(p.p2, 32 * 25);
  EXPECT_EQ(SgbmParams::p1For(7), 8 * 49);
  EXPECT_EQ(SgbmParams::p2For(7), 32 * 49);
  EXPECT_EQ(p.openCvDisp12MaxDiff(), 64);  // off: no disparity pair differs by numDisparities
  const std::string text = p.describe();
  for (const char* field : {"numDisparities=64", "blockSize=5", "minDisparity=0", "P1=200", "P2=800",
                            "disp12MaxDiff=off", "preFilterCap=31", "uniquenessRatio=10", "speckleWindowSize=0",
                            "speckleRange=0", "mode=MODE_SGBM"})
    EXPECT_NE(text.find(field), std::string::npos) << field << " missing from: " << text;
  EXPECT_EQ(text.find('\n'), std::string::npos);

  for (const SgbmMode mode : {SgbmMode::kSgbm, SgbmMode::kHH, SgbmMode::kSgbm3Way, SgbmMode::kHH4})
    EXPECT_EQ(golden::parseSgbmMode(golden::sgbmModeName(mode)), mode);
  EXPECT_EQ(golden::parseSgbmMode("MODE_HH"), std::nullopt);
  EXPECT_STREQ(golden::sgbmModeOpenCvName(SgbmMode::kSgbm3Way), "MODE_SGBM_3WAY");
}

TEST(RunStereoSGBM, EveryParameterReachesOpenCv) {
  const scenegen::Scene scene = smallScene();
  const SgbmParams base = SgbmParams::fromSad({9, 32});
  const golden::SgbmResult reference = golden::runStereoSGBM(scene.left, scene.right, base);
  // The same parameters give the same map, so a difference below is the parameter's doing.
  ASSERT_EQ(stereo::DisparityMap::mismatches(reference.map, golden::runStereoSGBM(scene.left, scene.right, base).map), 0);

  struct Change {
    const char* what;
    std::function<void(SgbmParams&)> apply;
  };
  const std::vector<Change> changes = {
      {"numDisparities", [](SgbmParams& p) { p.num_disparities = 48; }},
      {"blockSize", [](SgbmParams& p) { p.block_size = 7; }},
      {"P1", [](SgbmParams& p) { p.p1 = 20; }},
      {"P2", [](SgbmParams& p) { p.p2 = 4000; }},
      {"disp12MaxDiff", [](SgbmParams& p) { p.disp12_max_diff = 1; }},
      {"preFilterCap", [](SgbmParams& p) { p.prefilter_cap = 15; }},
      {"uniquenessRatio", [](SgbmParams& p) { p.uniqueness_ratio = 0; }},
      {"speckle filter", [](SgbmParams& p) { p.speckle_window_size = 40; p.speckle_range = 1; }},
      {"minDisparity", [](SgbmParams& p) { p.min_disparity = 2; }},
      {"mode hh", [](SgbmParams& p) { p.mode = SgbmMode::kHH; }},
      {"mode sgbm3way", [](SgbmParams& p) { p.mode = SgbmMode::kSgbm3Way; }},
      {"mode hh4", [](SgbmParams& p) { p.mode = SgbmMode::kHH4; }},
  };
  for (const Change& c : changes) {
    SgbmParams p = base;
    c.apply(p);
    const golden::SgbmResult changed = golden::runStereoSGBM(scene.left, scene.right, p);
    EXPECT_GT(stereo::DisparityMap::mismatches(reference.map, changed.map), 0) << c.what << " did not reach OpenCV";
  }
}

TEST(RunStereoSGBM, NoOutputCodeIsInvalidAndKnownShiftIsFound) {
  struct Case {
    int width, height, disparities, shift;
    SgbmMode mode;
  };
  for (const Case& c : {Case{97, 41, 16, 6, SgbmMode::kSgbm}, Case{131, 40, 48, 23, SgbmMode::kHH},
                        Case{90, 31, 32, 0, SgbmMode::kSgbm3Way}, Case{100, 36, 32, 17, SgbmMode::kHH4}}) {
    const auto pair = golden_test::shiftedPair({c.width, c.height}, c.shift, 40u + static_cast<std::uint64_t>(c.shift));
    SgbmParams p = SgbmParams::fromSad({9, c.disparities});
    p.mode = c.mode;
    const golden::SgbmResult r = golden::runStereoSGBM(pair.left, pair.right, p);
    const std::string where = std::to_string(c.width) + "x" + std::to_string(c.height) + " d" +
                              std::to_string(c.disparities) + " " + golden::sgbmModeName(c.mode);
    EXPECT_EQ(r.map.frac_bits, 4);
    EXPECT_GT(r.seconds, 0.0);
    // Valid exactly where the code is not (0 - 1) x 16; the columns before numDisparities never have a match.
    EXPECT_EQ(cv::countNonZero(r.map.valid != (r.map.value != -16)), 0) << where;
    EXPECT_EQ(cv::countNonZero(r.map.valid.colRange(0, p.num_disparities)), 0) << where;
    const long long valid = cv::countNonZero(r.map.valid);
    EXPECT_GT(valid, (c.width - p.num_disparities) * c.height * 8 / 10) << where;
    long long far = 0;
    for (int y = 0; y < c.height; ++y)
      for (int x = 0; x < c.width; ++x)
        if (r.map.valid(y, x) && std::abs(r.map.value(y, x) - 16 * c.shift) > 16) ++far;
    EXPECT_LE(far, valid / 100) << where;
  }
  // With minDisparity 2 the no-output code is (2 - 1) x 16 = 16: no pixel with it is valid, and the
  // columns before minDisparity + numDisparities have it.
  const auto pair = golden_test::shiftedPair({97, 41}, 6, 9);
  SgbmParams shifted = SgbmParams::fromSad({9, 16});
  shifted.min_disparity = 2;
  const golden::SgbmResult r = golden::runStereoSGBM(pair.left, pair.right, shifted);
  EXPECT_EQ(cv::countNonZero(r.map.valid != (r.map.value != 16)), 0);
  EXPECT_EQ(cv::countNonZero(r.map.value.colRange(0, 18) != 16), 0);
  EXPECT_GT(cv::countNonZero(r.map.valid), 0);
}

TEST(RunStereoSGBM, RestoresTheThreadCount) {
  const int original = cv::getNumThreads();
  cv::setNumThreads(2);
  const auto pair = golden_test::shiftedPair({90, 30}, 3, 9);
  golden::runStereoSGBM(pair.left, pair.right, SgbmParams::fromSad({9, 16}));
  EXPECT_EQ(cv::getNumThreads(), 2);
  cv::setNumThreads(original);
}

TEST(RunStereoSGBM, RefusesWhatOpenCvWouldChangeOrReject) {
  const cv::Mat1b a = golden_test::randomImage({90, 30}, 1), b = golden_test::randomImage({91, 30}, 2);
  const SgbmParams ok = SgbmParams::fromSad({9, 16});
  EXPECT_THROW(golden::runStereoSGBM(a, b, ok), stereo::InputError);
  EXPECT_THROW(golden::runStereoSGBM(cv::Mat1b(), a, ok), stereo::InputError);

  struct Bad {
    const char* parameter;  // the name the one-line message must carry
    std::function<void(SgbmParams&)> apply;
  };
  const std::vector<Bad> bad = {
      {"numDisparities", [](SgbmParams& p) { p.num_disparities = 24; }},
      {"numDisparities", [](SgbmParams& p) { p.num_disparities = 0; }},
      {"blockSize", [](SgbmParams& p) { p.block_size = 4; }},
      {"blockSize", [](SgbmParams& p) { p.block_size = 0; }},
      {"blockSize", [](SgbmParams& p) { p.block_size = 31; }},  // not smaller than the 30 rows
      {"P1", [](SgbmParams& p) { p.p1 = 0; }},
      {"P2", [](SgbmParams& p) { p.p2 = p.p1; }},
      {"disp12MaxDiff", [](SgbmParams& p) { p.disp12_max_diff = 0; }},
      {"disp12MaxDiff", [](SgbmParams& p) { p.disp12_max_diff = -2; }},
      {"preFilterCap", [](SgbmParams& p) { p.prefilter_cap = 14; }},
      {"preFilterCap", [](SgbmParams& p) { p.prefilter_cap = 32; }},
      {"preFilterCap", [](SgbmParams& p) { p.prefilter_cap = 129; }},
      {"uniquenessRatio", [](SgbmParams& p) { p.uniqueness_ratio = -1; }},
      {"speckleWindowSize", [](SgbmParams& p) { p.speckle_window_size = -1; }},
      {"speckleRange", [](SgbmParams& p) { p.speckle_range = -1; }},
  };
  for (const Bad& c : bad) {
    SgbmParams p = ok;
    c.apply(p);
    try {
      golden::runStereoSGBM(a, a, p);
      ADD_FAILURE() << c.parameter << ": accepted " << p.describe();
    } catch (const stereo::ConfigError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(c.parameter), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
  // The edges of what is accepted.
  for (const auto& apply : std::vector<std::function<void(SgbmParams&)>>{
           [](SgbmParams& p) { p.block_size = 1; }, [](SgbmParams& p) { p.prefilter_cap = 127; },
           [](SgbmParams& p) { p.p1 = 1; p.p2 = 2; }, [](SgbmParams& p) { p.disp12_max_diff = 1; }}) {
    SgbmParams p = ok;
    apply(p);
    EXPECT_NO_THROW(golden::runStereoSGBM(a, a, p)) << p.describe();
  }
}

}  // namespace
