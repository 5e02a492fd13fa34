// DisparityMap conversions and comparison, image loading and the two disparity writers.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "stereo/disparity_map.hpp"
#include "stereo/errors.hpp"
#include "stereo/image_io.hpp"
#include "stereo/pfm.hpp"
#include "test_support.hpp"

namespace {

using stereo::DisparityMap;
using stereo_test::TempDir;

DisparityMap makeMap(const cv::Mat1s& value, const cv::Mat1b& valid, int frac_bits) {
  DisparityMap m;
  m.value = value;
  m.valid = valid;
  m.frac_bits = frac_bits;
  return m;
}

TEST(DisparityMap, ToFloatDividesByTwoToTheFracBitsAndMarksInvalidInfinite) {
  const DisparityMap m = makeMap((cv::Mat1s(1, 4) << 56, -16, 7, 100), (cv::Mat1b(1, 4) << 255, 255, 255, 0), 4);
  const cv::Mat1f f = m.toFloat();
  ASSERT_EQ(f.size(), cv::Size(4, 1));
  EXPECT_FLOAT_EQ(f(0, 0), 3.5f);
  EXPECT_FLOAT_EQ(f(0, 1), -1.0f);
  EXPECT_FLOAT_EQ(f(0, 2), 0.4375f);
  EXPECT_TRUE(std::isinf(f(0, 3)) && f(0, 3) > 0);
}

TEST(DisparityMap, ToFloatWithoutFractionalBitsKeepsWholePixels) {
  const DisparityMap m = makeMap((cv::Mat1s(1, 2) << 0, 63), (cv::Mat1b(1, 2) << 255, 255), 0);
  const cv::Mat1f f = m.toFloat();
  EXPECT_EQ(f(0, 0), 0.0f);
  EXPECT_EQ(f(0, 1), 63.0f);
}

TEST(DisparityMap, MismatchesCountValueAndValidityDifferences) {
  // Pixel by pixel: same; value differs; validity differs; both invalid with different values (not counted).
  const DisparityMap a = makeMap((cv::Mat1s(1, 4) << 5, 6, 7, 8), (cv::Mat1b(1, 4) << 255, 255, 255, 0), 0);
  const DisparityMap b = makeMap((cv::Mat1s(1, 4) << 5, 9, 7, 1), (cv::Mat1b(1, 4) << 255, 255, 0, 0), 0);
  long long validity = -1;
  EXPECT_EQ(DisparityMap::mismatches(a, b, &validity), 2);
  EXPECT_EQ(validity, 1);
  EXPECT_EQ(DisparityMap::mismatches(a, a), 0);
}

TEST(DisparityMap, MismatchesCompareDisparitiesAcrossFixedPointFormats) {
  const DisparityMap whole = makeMap((cv::Mat1s(1, 2) << 3, 4), (cv::Mat1b(1, 2) << 255, 255), 0);
  const DisparityMap sixteenths = makeMap((cv::Mat1s(1, 2) << 48, 65), (cv::Mat1b(1, 2) << 255, 255), 4);
  EXPECT_EQ(DisparityMap::mismatches(whole, sixteenths), 1);  // 3 == 48/16, 4 != 65/16
}

TEST(DisparityMap, MismatchesRejectDifferentSizes) {
  const DisparityMap a = makeMap(cv::Mat1s(2, 2, short{0}), cv::Mat1b(2, 2, uchar{255}), 0);
  const DisparityMap b = makeMap(cv::Mat1s(2, 3, short{0}), cv::Mat1b(2, 3, uchar{255}), 0);
  EXPECT_THROW(DisparityMap::mismatches(a, b), std::invalid_argument);
}

TEST(ImageIo, LoadGrayConvertsColourAndKeepsSize) {
  TempDir dir;
  cv::Mat3b colour(5, 7, cv::Vec3b(10, 20, 30));
  stereo_test::writeImage(dir.file("c.ppm"), colour);
  const cv::Mat1b gray = stereo::loadGray(dir.file("c.ppm"));
  ASSERT_EQ(gray.size(), cv::Size(7, 5));
  cv::Mat expected;
  cv::cvtColor(colour, expected, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::countNonZero(gray != expected), 0);
}

TEST(ImageIo, LoadGrayRejectsMissingAndUndecodableFilesNamingThem) {
  TempDir dir;
  try {
    stereo::loadGray(dir.file("missing.png"));
    FAIL() << "no error for a missing file";
  } catch (const stereo::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.png"), std::string::npos) << e.what();
  }
  stereo_test::writeBytes(dir.file("junk.png"), "this is not an image");
  try {
    stereo::loadGray(dir.file("junk.png"));
    FAIL() << "no error for an undecodable file";
  } catch (const stereo::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("junk.png"), std::string::npos) << e.what();
  }
  stereo_test::writeBytes(dir.file("empty.png"), "");
  EXPECT_THROW(stereo::loadGray(dir.file("empty.png")), stereo::InputError);
  EXPECT_THROW(stereo::loadGray(dir.path().string()), stereo::InputError);
}

TEST(ImageIo, WriteDisparityPfmStoresPixelsAndInfinityForInvalid) {
  TempDir dir;
  const DisparityMap m = makeMap((cv::Mat1s(2, 2) << 16, 40, 0, 7), (cv::Mat1b(2, 2) << 255, 255, 255, 0), 4);
  stereo::writeDisparityPfm(dir.file("d.pfm"), m);
  const cv::Mat1f back = stereo::readPfm(dir.file("d.pfm"));
  ASSERT_EQ(back.size(), cv::Size(2, 2));
  EXPECT_EQ(back(0, 0), 1.0f);
  EXPECT_EQ(back(0, 1), 2.5f);
  EXPECT_EQ(back(1, 0), 0.0f);
  EXPECT_TRUE(std::isinf(back(1, 1)));
}

TEST(ImageIo, WriteDisparityPngMapsZeroToMaxThroughJetAndInvalidToBlack) {
  TempDir dir;
  const DisparityMap m = makeMap((cv::Mat1s(1, 4) << 0, 32, 90, 5), (cv::Mat1b(1, 4) << 255, 255, 255, 0), 0);
  stereo::writeDisparityPng(dir.file("d.png"), m, 64);
  const cv::Mat3b back = cv::imread(dir.file("d.png"), cv::IMREAD_COLOR);
  ASSERT_EQ(back.size(), cv::Size(4, 1));
  const cv::Mat1b levels = (cv::Mat1b(1, 3) << 0, 128, 255);
  cv::Mat3b jet;
  cv::applyColorMap(levels, jet, cv::COLORMAP_JET);
  EXPECT_EQ(back(0, 0), jet(0, 0));
  EXPECT_EQ(back(0, 1), jet(0, 1));  // 32 / 64 * 255 = 127.5 rounds to 128
  EXPECT_EQ(back(0, 2), jet(0, 2));  // beyond max_disparity saturates
  EXPECT_EQ(back(0, 3), cv::Vec3b(0, 0, 0));
  EXPECT_NE(jet(0, 0), cv::Vec3b(0, 0, 0));  // black stays free for "invalid"
}

TEST(ImageIo, WriteDisparityPngFailureIsAnInputError) {
  TempDir dir;
  const DisparityMap m = makeMap(cv::Mat1s(2, 2, short{1}), cv::Mat1b(2, 2, uchar{255}), 0);
  EXPECT_THROW(stereo::writeDisparityPng(dir.file("no/such/folder/d.png"), m, 16), stereo::InputError);
  EXPECT_THROW(stereo::writeDisparityPng(dir.file("d.unknown_extension"), m, 16), stereo::InputError);
}

}  // namespace
