// The sanity checks (stereo/sanity.hpp) and the warnings collector: each check seen to fire on the mistake it is
// for and seen silent on the correct input.
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "stereo/sanity.hpp"
#include "stereo/warnings.hpp"

namespace {

// A random-texture pair with a constant disparity d: right(x) = left(x + d).
void shiftedPair(int d, cv::Mat1b& left, cv::Mat1b& right) {
  cv::theRNG().state = 7;
  left.create(48, 96);
  cv::randu(left, 0, 255);
  right = cv::Mat1b(48, 96, uchar{0});
  left.colRange(d, 96).copyTo(right.colRange(0, 96 - d));
}

TEST(Warnings, PrintsOnceKeepsAndSerialises) {
  std::ostringstream err;
  stereo::Warnings w("tool", &err);
  EXPECT_TRUE(w.empty());
  w.add("a", "first");
  w.add("a", "first");  // once per frame, reported once
  w.add("b", "second");
  EXPECT_EQ(err.str(), "tool: warning: first\ntool: warning: second\n");
  EXPECT_TRUE(w.has("b"));
  EXPECT_FALSE(w.has("c"));
  const nlohmann::json j = w.toJson();
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["id"], "a");
  EXPECT_EQ(j[1]["message"], "second");
}

TEST(Sanity, SwappedPairIsSeenAndTheRightOrderIsNot) {
  cv::Mat1b left, right;
  shiftedPair(6, left, right);
  const stereo::PairOrder good = stereo::estimatePairOrder(left, right, 16);
  EXPECT_FALSE(good.swapped()) << good.positive << " positive, " << good.negative << " negative";
  EXPECT_GT(good.positive, 100);
  const stereo::PairOrder bad = stereo::estimatePairOrder(right, left, 16);
  EXPECT_TRUE(bad.swapped()) << bad.positive << " positive, " << bad.negative << " negative";
  stereo::Warnings w("t", nullptr);
  stereo::checkPairOrder(left, right, 16, w);
  EXPECT_TRUE(w.empty());
  stereo::checkPairOrder(right, left, 16, w);
  EXPECT_TRUE(w.has("left_right_swapped"));
  // A flat pair has no textured window: nothing to say.
  EXPECT_FALSE(stereo::estimatePairOrder(cv::Mat1b(48, 96, uchar{9}), cv::Mat1b(48, 96, uchar{9}), 16).swapped());
}

TEST(Sanity, GroundTruthBeyondTheDisparitiesOrTheImage) {
  stereo::GroundTruth truth{cv::Mat1f(10, 100, 20.0f), cv::Mat1b(10, 100, uchar{255})};
  truth.disparity.rowRange(0, 3).setTo(70.0f);  // 30 % beyond 64
  stereo::Warnings w("t", nullptr);
  stereo::checkGroundTruthRange(truth, 80, 100, w);
  EXPECT_TRUE(w.empty());
  stereo::checkGroundTruthRange(truth, 64, 100, w);
  ASSERT_TRUE(w.has("gt_beyond_disparities"));
  EXPECT_NE(w.all()[0].message.find("30.0 %"), std::string::npos) << w.all()[0].message;
  EXPECT_NE(w.all()[0].message.find("--disparities 80"), std::string::npos) << w.all()[0].message;
  // A truth within 1 px of D - 1 (Middlebury 2014's 63.04 at ndisp 64) is still found at bad1: no warning.
  stereo::GroundTruth near{cv::Mat1f(10, 100, 63.04f), cv::Mat1b(10, 100, uchar{255})};
  stereo::Warnings quiet("t", nullptr);
  stereo::checkGroundTruthRange(near, 64, 100, quiet);
  EXPECT_TRUE(quiet.empty()) << quiet.all()[0].message;
  truth.disparity(5, 5) = 150.0f;  // beyond the width: the scale is wrong
  stereo::Warnings wide("t", nullptr);
  stereo::checkGroundTruthRange(truth, 64, 100, wide);
  EXPECT_TRUE(wide.has("gt_beyond_width"));
}

TEST(Sanity, ScaleForPfmAndMostlyBadResults) {
  stereo::Warnings w("t", nullptr);
  stereo::checkScaleForPfm("disp0GT.pfm", std::nullopt, w);
  stereo::checkScaleForPfm("disp0GT.pfm", 1.0, w);
  stereo::checkScaleForPfm("disp2.pgm", 4.0, w);
  EXPECT_TRUE(w.empty());
  stereo::checkScaleForPfm("disp0GT.PFM", 4.0, w);
  EXPECT_TRUE(w.has("gt_scale_for_pfm"));
  stereo::Metrics m;
  m.evaluated_pixels = 100;
  m.bad1 = 0.9;
  stereo::checkAccuracy(m, "the model", w);
  EXPECT_FALSE(w.has("mostly_bad"));
  m.bad1 = 0.95;
  stereo::checkAccuracy(m, "the model", w);
  EXPECT_TRUE(w.has("mostly_bad"));
}

}  // namespace
