// Middlebury metrics on hand-made maps, with every expected figure worked out by hand below.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "stereo/errors.hpp"
#include "stereo/metrics.hpp"

namespace {

using stereo::GroundTruth;

// 3x3 scene, truth 10 everywhere except (0,0) unknown; region excludes (2,2); estimate invalid at (0,1).
// The three excluded pixels carry an error of 90 so that counting any of them would show.
struct HandMade {
  cv::Mat1f estimate = (cv::Mat1f(3, 3) << 100, 100, 10,       // (0,0) unknown truth, (0,1) invalid, error 0
                        10.5f, 9.25f, 11.5f,                   // errors 0.5, 0.75, 1.5
                        7, 15, 100);                           // errors 3, 5, (2,2) outside the region
  cv::Mat1b valid = (cv::Mat1b(3, 3) << 255, 0, 255, 255, 255, 255, 255, 255, 255);
  cv::Mat1b region = (cv::Mat1b(3, 3) << 255, 255, 255, 255, 255, 255, 255, 255, 0);
  GroundTruth truth{cv::Mat1f(3, 3, 10.0f), (cv::Mat1b(3, 3) << 0, 255, 255, 255, 255, 255, 255, 255, 255)};
};

TEST(Metrics, HandMadeMapsGiveTheHandComputedFigures) {
  const HandMade h;
  const stereo::Metrics m = stereo::evaluate(h.estimate, h.valid, h.truth, h.region);
  // Region with truth: 9 - (0,0) - (2,2) = 7 pixels; evaluated: 7 - (0,1) = 6.
  EXPECT_EQ(m.region_pixels, 7);
  EXPECT_EQ(m.evaluated_pixels, 6);
  EXPECT_DOUBLE_EQ(m.coverage, 6.0 / 7.0);
  // |errors| = 0, 0.5, 0.75, 1.5, 3, 5; "bad" is strictly greater than the threshold, so 0.5 is not bad05.
  EXPECT_DOUBLE_EQ(m.bad05, 4.0 / 6.0);
  EXPECT_DOUBLE_EQ(m.bad1, 3.0 / 6.0);
  EXPECT_DOUBLE_EQ(m.bad2, 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(m.bad4, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(m.avg_err, 10.75 / 6.0);                                   // 0 + .5 + .75 + 1.5 + 3 + 5
  EXPECT_DOUBLE_EQ(m.rms, std::sqrt(37.0625 / 6.0));                          // 0 + .25 + .5625 + 2.25 + 9 + 25
}

TEST(Metrics, ErrorsExactlyAtEachThresholdAreNotBad) {
  // Truth 10; errors exactly 0.5, 1, 2 and 4 (all exact in binary floating point), and one just above 4.
  const cv::Mat1f estimate = (cv::Mat1f(1, 5) << 10.5f, 11, 8, 14, 14.25f);
  const cv::Mat1b valid(1, 5, static_cast<unsigned char>(255));
  const GroundTruth truth{cv::Mat1f(1, 5, 10.0f), cv::Mat1b(1, 5, static_cast<unsigned char>(255))};
  const stereo::Metrics m = stereo::evaluate(estimate, valid, truth);
  // bad_t counts errors strictly above t: bad05 {1, 2, 4, 4.25}, bad1 {2, 4, 4.25}, bad2 {4, 4.25}, bad4 {4.25}.
  EXPECT_DOUBLE_EQ(m.bad05, 4.0 / 5.0);
  EXPECT_DOUBLE_EQ(m.bad1, 3.0 / 5.0);
  EXPECT_DOUBLE_EQ(m.bad2, 2.0 / 5.0);
  EXPECT_DOUBLE_EQ(m.bad4, 1.0 / 5.0);
}

TEST(Metrics, EmptyRegionMeansEveryKnownPixel) {
  const HandMade h;
  const stereo::Metrics m = stereo::evaluate(h.estimate, h.valid, h.truth);
  // Now (2,2) counts: 8 pixels with truth, 7 evaluated, errors 0, .5, .75, 1.5, 3, 5, 90.
  EXPECT_EQ(m.region_pixels, 8);
  EXPECT_EQ(m.evaluated_pixels, 7);
  EXPECT_DOUBLE_EQ(m.coverage, 7.0 / 8.0);
  EXPECT_DOUBLE_EQ(m.bad4, 2.0 / 7.0);
  EXPECT_DOUBLE_EQ(m.avg_err, 100.75 / 7.0);
  EXPECT_DOUBLE_EQ(m.rms, std::sqrt(8137.0625 / 7.0));
}

TEST(Metrics, NonFiniteEstimateCountsAsNoEstimate) {
  HandMade h;
  h.estimate(1, 0) = std::numeric_limits<float>::infinity();  // was the 0.5 error
  const stereo::Metrics m = stereo::evaluate(h.estimate, h.valid, h.truth, h.region);
  EXPECT_EQ(m.region_pixels, 7);
  EXPECT_EQ(m.evaluated_pixels, 5);
  EXPECT_DOUBLE_EQ(m.bad05, 4.0 / 5.0);
  EXPECT_DOUBLE_EQ(m.avg_err, 10.25 / 5.0);
}

TEST(Metrics, NothingEvaluatedGivesZerosNotNaN) {
  const HandMade h;
  const stereo::Metrics m = stereo::evaluate(h.estimate, cv::Mat1b(3, 3, uchar{0}), h.truth, h.region);
  EXPECT_EQ(m.region_pixels, 7);
  EXPECT_EQ(m.evaluated_pixels, 0);
  EXPECT_EQ(m.coverage, 0.0);
  EXPECT_EQ(m.bad1, 0.0);
  EXPECT_EQ(m.rms, 0.0);
}

TEST(Metrics, SizeMismatchIsAnInputError) {
  const HandMade h;
  EXPECT_THROW(stereo::evaluate(cv::Mat1f(3, 4, 0.0f), cv::Mat1b(3, 4, uchar{255}), h.truth), stereo::InputError);
  EXPECT_THROW(stereo::evaluate(h.estimate, cv::Mat1b(2, 3, uchar{255}), h.truth), stereo::InputError);
  EXPECT_THROW(stereo::evaluate(h.estimate, h.valid, h.truth, cv::Mat1b(3, 2, uchar{255})), stereo::InputError);
}

}  // namespace
