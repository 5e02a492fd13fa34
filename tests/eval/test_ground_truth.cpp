// Ground truth in each published form (8-bit PGM/PNG, 16-bit PNG, PFM), the masks per kind, and the
// non-occlusion mask derived from left and right ground truth.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "stereo/errors.hpp"
#include "stereo/ground_truth.hpp"
#include "stereo/pfm.hpp"
#include "test_support.hpp"

namespace {

using stereo::GroundTruth;
using stereo::MaskKind;
using stereo_test::TempDir;
using stereo_test::writeImage;

TEST(GroundTruth, EightBitPgmIsValueOverScaleWithZeroUnknown) {
  TempDir dir;
  writeImage(dir.file("disp2.pgm"), (cv::Mat1b(1, 4) << 0, 4, 10, 255));
  const GroundTruth gt = stereo::loadGroundTruth(dir.file("disp2.pgm"), 4.0);
  ASSERT_EQ(gt.disparity.size(), cv::Size(4, 1));
  ASSERT_EQ(gt.known.size(), cv::Size(4, 1));
  EXPECT_EQ(gt.known(0, 0), 0);
  EXPECT_EQ(gt.known(0, 1), 255);
  EXPECT_FLOAT_EQ(gt.disparity(0, 1), 1.0f);
  EXPECT_FLOAT_EQ(gt.disparity(0, 2), 2.5f);
  EXPECT_FLOAT_EQ(gt.disparity(0, 3), 63.75f);
  EXPECT_EQ(cv::countNonZero(gt.known), 3);
}

TEST(GroundTruth, EightBitPngWithScaleThree) {
  TempDir dir;
  writeImage(dir.file("disp1.png"), (cv::Mat1b(2, 2) << 3, 0, 224, 1));
  const GroundTruth gt = stereo::loadGroundTruth(dir.file("disp1.png"), 3.0);
  EXPECT_FLOAT_EQ(gt.disparity(0, 0), 1.0f);
  EXPECT_EQ(gt.known(0, 1), 0);
  EXPECT_FLOAT_EQ(gt.disparity(1, 0), 224.0f / 3.0f);
  EXPECT_FLOAT_EQ(gt.disparity(1, 1), 1.0f / 3.0f);
  EXPECT_EQ(cv::countNonZero(gt.known), 3);
}

TEST(GroundTruth, SixteenBitPngKeepsFullRange) {
  TempDir dir;
  writeImage(dir.file("d16.png"), (cv::Mat1w(1, 4) << 0, 256, 1000, 65535));
  const GroundTruth gt = stereo::loadGroundTruth(dir.file("d16.png"), 256.0);
  EXPECT_EQ(gt.known(0, 0), 0);
  EXPECT_FLOAT_EQ(gt.disparity(0, 1), 1.0f);
  EXPECT_FLOAT_EQ(gt.disparity(0, 2), 1000.0f / 256.0f);
  EXPECT_FLOAT_EQ(gt.disparity(0, 3), 65535.0f / 256.0f);
  EXPECT_EQ(cv::countNonZero(gt.known), 3);
}

TEST(GroundTruth, PfmNonFiniteIsUnknownAndScaleDivides) {
  TempDir dir;
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  stereo::writePfm(dir.file("disp0GT.pfm"), (cv::Mat1f(1, 4) << 12.5f, inf, nan, 0.0f));
  const GroundTruth gt = stereo::loadGroundTruth(dir.file("disp0GT.pfm"), 1.0);
  EXPECT_FLOAT_EQ(gt.disparity(0, 0), 12.5f);
  EXPECT_EQ(gt.known(0, 1), 0);
  EXPECT_EQ(gt.known(0, 2), 0);
  EXPECT_EQ(gt.known(0, 3), 255);  // in a PFM, 0 is a real disparity
  EXPECT_FLOAT_EQ(stereo::loadGroundTruth(dir.file("disp0GT.pfm"), 2.0).disparity(0, 0), 6.25f);
}

TEST(GroundTruth, PfmIsRecognisedByContentWhateverTheExtension) {
  TempDir dir;
  stereo::writePfm(dir.file("renamed.gt"), (cv::Mat1f(1, 1) << 7.5f));
  EXPECT_FLOAT_EQ(stereo::loadGroundTruth(dir.file("renamed.gt"), 1.0).disparity(0, 0), 7.5f);
}

TEST(GroundTruth, RejectsColourImagesBadScalesAndMissingFiles) {
  TempDir dir;
  writeImage(dir.file("colour.png"), cv::Mat3b(2, 2, cv::Vec3b(1, 2, 3)));
  EXPECT_THROW(stereo::loadGroundTruth(dir.file("colour.png"), 1.0), stereo::InputError);
  writeImage(dir.file("grey_rgb.png"), cv::Mat3b(2, 2, cv::Vec3b(8, 8, 8)));
  EXPECT_FLOAT_EQ(stereo::loadGroundTruth(dir.file("grey_rgb.png"), 4.0).disparity(1, 1), 2.0f);  // grey palette
  writeImage(dir.file("g.pgm"), cv::Mat1b(2, 2, uchar{8}));
  EXPECT_THROW(stereo::loadGroundTruth(dir.file("g.pgm"), 0.0), stereo::InputError);
  EXPECT_THROW(stereo::loadGroundTruth(dir.file("g.pgm"), -4.0), stereo::InputError);
  EXPECT_THROW(stereo::loadGroundTruth(dir.file("g.pgm"), std::nan("")), stereo::InputError);
  EXPECT_THROW(stereo::loadGroundTruth(dir.file("missing.pgm"), 1.0), stereo::InputError);
  stereo_test::writeBytes(dir.file("bad.pfm"), "Pf\n2 2\n-1\n");
  EXPECT_THROW(stereo::loadGroundTruth(dir.file("bad.pfm"), 1.0), stereo::InputError);
}

// Each published mask kind: only 255 is "in the region"; 128 (disc: other non-occluded; mask0nocc: occluded)
// is outside it.
TEST(Masks, EachKindSelectsItsRegion) {
  TempDir dir;
  writeImage(dir.file("nonocc.png"), (cv::Mat1b(1, 3) << 255, 0, 255));
  writeImage(dir.file("all.png"), (cv::Mat1b(1, 3) << 255, 255, 0));
  writeImage(dir.file("disc.png"), (cv::Mat1b(1, 3) << 255, 128, 0));
  writeImage(dir.file("mask0nocc.png"), (cv::Mat1b(1, 3) << 128, 255, 0));
  const auto row = [](const cv::Mat1b& m) { return std::vector<int>{m(0, 0), m(0, 1), m(0, 2)}; };
  EXPECT_EQ(row(stereo::loadMask(dir.file("nonocc.png"), MaskKind::kNonOccluded)), (std::vector<int>{255, 0, 255}));
  EXPECT_EQ(row(stereo::loadMask(dir.file("all.png"), MaskKind::kAll)), (std::vector<int>{255, 255, 0}));
  EXPECT_EQ(row(stereo::loadMask(dir.file("disc.png"), MaskKind::kDiscontinuity)), (std::vector<int>{255, 0, 0}));
  EXPECT_EQ(row(stereo::loadMask(dir.file("mask0nocc.png"), MaskKind::kMask0Nocc)), (std::vector<int>{0, 255, 0}));
}

// Middlebury's nonocc.png and disc.png are palette PNGs, which OpenCV decodes as three equal channels.
TEST(Masks, GreyStoredAsColourIsAccepted) {
  TempDir dir;
  writeImage(dir.file("disc.png"), (cv::Mat3b(1, 3) << cv::Vec3b(255, 255, 255), cv::Vec3b(128, 128, 128),
                                    cv::Vec3b(0, 0, 0)));
  const cv::Mat1b region = stereo::loadMask(dir.file("disc.png"), MaskKind::kDiscontinuity);
  ASSERT_EQ(region.size(), cv::Size(3, 1));
  EXPECT_EQ(region(0, 0), 255);
  EXPECT_EQ(region(0, 1), 0);
  EXPECT_EQ(region(0, 2), 0);
}

TEST(Masks, RejectValuesTheKindDoesNotUseAndColourImages) {
  TempDir dir;
  writeImage(dir.file("grey.png"), (cv::Mat1b(1, 2) << 255, 128));
  EXPECT_THROW(stereo::loadMask(dir.file("grey.png"), MaskKind::kNonOccluded), stereo::InputError);
  EXPECT_THROW(stereo::loadMask(dir.file("grey.png"), MaskKind::kAll), stereo::InputError);
  writeImage(dir.file("odd.png"), (cv::Mat1b(1, 2) << 255, 17));
  EXPECT_THROW(stereo::loadMask(dir.file("odd.png"), MaskKind::kMask0Nocc), stereo::InputError);
  writeImage(dir.file("colour.png"), cv::Mat3b(1, 2, cv::Vec3b(255, 0, 255)));
  EXPECT_THROW(stereo::loadMask(dir.file("colour.png"), MaskKind::kNonOccluded), stereo::InputError);
  writeImage(dir.file("w16.png"), cv::Mat1w(1, 2, ushort{255}));
  EXPECT_THROW(stereo::loadMask(dir.file("w16.png"), MaskKind::kNonOccluded), stereo::InputError);
  EXPECT_THROW(stereo::loadMask(dir.file("missing.png"), MaskKind::kNonOccluded), stereo::InputError);
}

GroundTruth fromRow(const std::vector<float>& d) {
  // NaN in the list marks "unknown".
  GroundTruth gt{cv::Mat1f(1, static_cast<int>(d.size()), 0.0f), cv::Mat1b(1, static_cast<int>(d.size()), uchar{0})};
  for (int x = 0; x < static_cast<int>(d.size()); ++x) {
    if (std::isnan(d[x])) continue;
    gt.disparity(0, x) = d[x];
    gt.known(0, x) = 255;
  }
  return gt;
}

std::vector<int> maskRow(const cv::Mat1b& m) {
  std::vector<int> out;
  for (int x = 0; x < m.cols; ++x) out.push_back(m(0, x) ? 1 : 0);
  return out;
}

// A foreground strip (d = 3) over a background (d = 1). Left x = 4..6 shows the strip, which the right view
// sees at x = 1..3; left x = 2, 3 (background just left of the strip) are hidden behind it in the right view.
TEST(DerivedOcclusion, HandMadePairFollowsTheRule) {
  const float u = std::nanf("");
  const GroundTruth left = fromRow({u, 1, 1, 1, 3, 3, 3, 1, 1, 1});
  const GroundTruth right = fromRow({1, 3, 3, 3, 1, 1, 1, 1, 1, u});
  // x = 0: unknown. x = 1 -> xr 0 (bg, agrees). x = 2, 3 -> xr 1, 2 hold the strip (|3 - 1| = 2 > 1).
  // x = 4..6 -> xr 1..3 (strip, agrees). x = 7..9 -> xr 6..8 (bg, agrees).
  EXPECT_EQ(maskRow(stereo::deriveNonOccludedMask(left, right)), (std::vector<int>{0, 1, 0, 0, 1, 1, 1, 1, 1, 1}));
}

TEST(DerivedOcclusion, OutsideTheImageUnknownRightAndTolerance) {
  const float u = std::nanf("");
  // x = 0: d 3 -> xr -3, outside. x = 1: d 1.5 -> xr round(-0.5) = -1, outside. x = 2: d 1.4 -> xr 1 (dR 1,
  // off by 0.4). x = 3: d 1 -> xr 2, right unknown. x = 4: d 0 -> xr 4 (dR 2, off by 2). x = 5: d 0.5 ->
  // round(4.5) = 5 (dR 0.5).
  const GroundTruth left = fromRow({3, 1.5f, 1.4f, 1, 0, 0.5f});
  const GroundTruth right = fromRow({1, 1, u, 1, 2, 0.5f});
  EXPECT_EQ(maskRow(stereo::deriveNonOccludedMask(left, right)), (std::vector<int>{0, 0, 1, 0, 0, 1}));
  EXPECT_EQ(maskRow(stereo::deriveNonOccludedMask(left, right, 0.3f)), (std::vector<int>{0, 0, 0, 0, 0, 1}));
  EXPECT_EQ(maskRow(stereo::deriveNonOccludedMask(left, right, 2.0f)), (std::vector<int>{0, 0, 1, 0, 1, 1}));
}

TEST(DerivedOcclusion, HugeOrNonFiniteDisparitiesAreOccludedNotUndefined) {
  GroundTruth left = fromRow({1e30f, -1e30f, 0});
  left.disparity(0, 2) = std::numeric_limits<float>::infinity();  // known but infinite: a caller's bad input
  const GroundTruth right = fromRow({0, 0, 0});
  EXPECT_EQ(maskRow(stereo::deriveNonOccludedMask(left, right)), (std::vector<int>{0, 0, 0}));
}

TEST(DerivedOcclusion, SizeMismatchIsAnInputError) {
  EXPECT_THROW(stereo::deriveNonOccludedMask(fromRow({1, 1}), fromRow({1, 1, 1})), stereo::InputError);
}

}  // namespace
