// Unit tests of the cv::StereoBM runner: parameter mapping, output conversion (4 fractional bits, FILTERED ->
// invalid), agreement with a known shift, its valid region against the golden model's, and its input checks.
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "golden/opencv_bm.hpp"
#include "golden/sad.hpp"
#include "stereo/config.hpp"
#include "stereo/errors.hpp"
#include "test_images.hpp"

namespace {

using golden_test::randomImage;
using golden_test::shiftedPair;

// StereoBM with its post-filters off: inside the valid region nothing is rejected.
golden::BmParams unfiltered(const stereo::SadConfig& config) {
  golden::BmParams p = golden::BmParams::fromSad(config);
  p.texture_threshold = 0;
  p.uniqueness_ratio = 0;
  return p;
}

TEST(BmParams, FromSadRaisesWindowAndRoundsDisparitiesUp) {
  struct Map {
    int window, disparities, block_size, num_disparities;
  };
  for (const Map& m : {Map{3, 1, 5, 16}, Map{5, 16, 5, 16}, Map{9, 64, 9, 64}, Map{31, 65, 31, 80}, Map{7, 256, 7, 256}}) {
    const golden::BmParams p = golden::BmParams::fromSad({m.window, m.disparities});
    EXPECT_EQ(p.block_size, m.block_size) << "window " << m.window;
    EXPECT_EQ(p.num_disparities, m.num_disparities) << "disparities " << m.disparities;
  }
  // Everything else keeps cv::StereoBM::create's defaults.
  const golden::BmParams p = golden::BmParams::fromSad({9, 64});
  EXPECT_EQ(p.min_disparity, 0);
  EXPECT_EQ(p.prefilter_type, 1);
  EXPECT_EQ(p.prefilter_size, 9);
  EXPECT_EQ(p.prefilter_cap, 31);
  EXPECT_EQ(p.texture_threshold, 10);
  EXPECT_EQ(p.uniqueness_ratio, 15);
  EXPECT_EQ(p.speckle_window_size, 0);
  EXPECT_EQ(p.speckle_range, 0);
  EXPECT_EQ(p.disp12_max_diff, -1);
}

TEST(BmParams, DescribeNamesEveryField) {
  const std::string text = golden::BmParams::fromSad({9, 64}).describe();
  for (const char* field :
       {"numDisparities=64", "blockSize=9", "minDisparity=0", "preFilterType=XSOBEL", "preFilterSize=9",
        "preFilterCap=31", "textureThreshold=10", "uniquenessRatio=15", "speckleWindowSize=0", "speckleRange=0",
        "disp12MaxDiff=-1"})
    EXPECT_NE(text.find(field), std::string::npos) << field << " missing from: " << text;
  EXPECT_EQ(text.find('\n'), std::string::npos);
}

TEST(RunStereoBM, KnownShiftWithinOnePixelAndValidRegionEqualsGolden) {
  struct Case {
    int width, height, window, disparities, shift;
  };
  for (const Case& c : {Case{97, 41, 5, 16, 6}, Case{151, 63, 9, 64, 23}, Case{150, 64, 9, 32, 31},
                        Case{131, 51, 21, 48, 0}}) {
    const stereo::SadConfig config{c.window, c.disparities};
    const auto pair = shiftedPair({c.width, c.height}, c.shift, 17u + static_cast<std::uint64_t>(c.shift));
    const golden::BmResult bm = golden::runStereoBM(pair.left, pair.right, unfiltered(config));
    const std::string where = std::to_string(c.width) + "x" + std::to_string(c.height) + " w" +
                              std::to_string(c.window) + " d" + std::to_string(c.disparities);

    EXPECT_EQ(bm.map.frac_bits, 4);
    EXPECT_GT(bm.seconds, 0.0);
    const cv::Mat1b region = golden::validRegion(pair.left.size(), config);
    EXPECT_EQ(cv::countNonZero(bm.map.valid != region), 0) << where;
    ASSERT_GT(cv::countNonZero(bm.map.valid), 0) << where;

    long long far = 0;
    for (int y = 0; y < c.height; ++y)
      for (int x = 0; x < c.width; ++x)
        if (bm.map.valid(y, x) && std::abs(bm.map.value(y, x) - 16 * c.shift) > 16) ++far;
    EXPECT_EQ(far, 0) << where;
  }
}

TEST(RunStereoBM, FilteredBecomesInvalid) {
  // Flat images have no texture: the default texture threshold (10) filters every pixel.
  const cv::Mat1b flat(40, 90, 100);
  const golden::BmResult none = golden::runStereoBM(flat, flat, golden::BmParams::fromSad({9, 16}));
  EXPECT_EQ(cv::countNonZero(none.map.valid), 0);
  EXPECT_EQ(cv::countNonZero(none.map.value != -16), 0);

  // Random texture with the default uniqueness check: some pixels inside the region are filtered too; validity
  // must be exactly "value is not FILTERED", and nothing outside the region is valid.
  const auto pair = shiftedPair({120, 50}, 4, 5);
  const stereo::SadConfig config{9, 32};
  const golden::BmResult bm = golden::runStereoBM(pair.left, pair.right, golden::BmParams::fromSad(config));
  EXPECT_EQ(cv::countNonZero(bm.map.valid != (bm.map.value != -16)), 0);
  EXPECT_EQ(cv::countNonZero(bm.map.valid & ~golden::validRegion(pair.left.size(), config)), 0);
  EXPECT_GT(cv::countNonZero(bm.map.valid), 0);

  // With minDisparity 2, FILTERED is 16 * (2 - 1) = 16.
  golden::BmParams shifted = golden::BmParams::fromSad({9, 16});
  shifted.min_disparity = 2;
  const golden::BmResult flat_shifted = golden::runStereoBM(flat, flat, shifted);
  EXPECT_EQ(cv::countNonZero(flat_shifted.map.valid), 0);
}

TEST(RunStereoBM, RestoresTheThreadCount) {
  const int original = cv::getNumThreads();
  cv::setNumThreads(2);
  const auto pair = shiftedPair({90, 30}, 3, 9);
  golden::runStereoBM(pair.left, pair.right, golden::BmParams::fromSad({9, 16}));
  EXPECT_EQ(cv::getNumThreads(), 2);
  cv::setNumThreads(original);
}

TEST(RunStereoBM, BadInputsBecomeOurErrors) {
  const cv::Mat1b a = randomImage({90, 30}, 1), b = randomImage({91, 30}, 2);
  const golden::BmParams ok = golden::BmParams::fromSad({9, 16});
  EXPECT_THROW(golden::runStereoBM(a, b, ok), stereo::InputError);
  EXPECT_THROW(golden::runStereoBM(cv::Mat1b(), a, ok), stereo::InputError);

  auto with = [&](auto change) {
    golden::BmParams p = ok;
    change(p);
    return p;
  };
  EXPECT_THROW(golden::runStereoBM(a, a, with([](golden::BmParams& p) { p.block_size = 8; })), stereo::ConfigError);
  EXPECT_THROW(golden::runStereoBM(a, a, with([](golden::BmParams& p) { p.block_size = 3; })), stereo::ConfigError);
  EXPECT_THROW(golden::runStereoBM(a, a, with([](golden::BmParams& p) { p.block_size = 31; })), stereo::ConfigError);
  EXPECT_THROW(golden::runStereoBM(a, a, with([](golden::BmParams& p) { p.num_disparities = 24; })),
               stereo::ConfigError);
  EXPECT_THROW(golden::runStereoBM(a, a, with([](golden::BmParams& p) { p.prefilter_cap = 64; })),
               stereo::ConfigError);
  EXPECT_THROW(golden::runStereoBM(a, a, with([](golden::BmParams& p) { p.prefilter_size = 4; })),
               stereo::ConfigError);
  EXPECT_THROW(golden::runStereoBM(a, a, with([](golden::BmParams& p) { p.texture_threshold = -1; })),
               stereo::ConfigError);
}

}  // namespace
