// stereo_tb's comparison with cv::StereoBM under disp12MaxDiff (tb::FrameScorer), without a simulation: a map equal
// to the golden model's with the valid region's votes passes, and its differences from cv::StereoBM are exactly the
// border-vote pixels; one pixel changed elsewhere, or cv::StereoBM's own answer at the border-vote pixels, fails.
#include <gtest/gtest.h>

#include "../support/pipeline_config.hpp"
#include "frame_scorer.hpp"
#include "generator/scene_generator.hpp"
#include "golden/bm.hpp"

namespace {

// No frames: the scorer reads ground truth only when there is some.
class NoFrames : public tb::FrameSequence {
 public:
  std::size_t count() const override { return 0; }
  cv::Size frameSize(std::size_t) const override { return {}; }
  tb::Frame load(std::size_t) override { return {}; }
};

struct Scored {
  long long unexplained, border, mismatches;
  bool passed;
};

Scored score(const stereo::PipelineConfig& config, const tb::Frame& frame, const stereo::DisparityMap& output) {
  NoFrames none;
  tb::GroundTruthFrames truth({}, 1.0, none);
  tb::FrameScorer scorer(config, truth, cv::Mat1b(), false);
  tb::FrameOutcome f;
  f.frame = &frame;
  f.output = &output;
  f.compared_pixels = static_cast<long long>(output.value.total());
  scorer(f);
  const tb::FrameRow& row = scorer.rows().at(0);
  return {scorer.opencvUnexplained(), scorer.opencvBorderVotePixels(), scorer.opencvMismatches(), row.passed};
}

TEST(FrameScorerLeftRight, OnlyTheBorderVotePixelsMayDifferFromStereoBm) {
  stereo::PipelineConfig config = testcfg::pipeline(5, 16, 16, 256);
  config.mode = stereo::Mode::kOpenCvBm;
  config.bm.texture_threshold = 0;
  config.bm.uniqueness_ratio = 0;
  config.bm.disp12_max_diff = 0;
  const stereo::BmConfig bm = config.bmConfig();
  // A scene whose border columns' votes decide somewhere: the first seed that has such pixels.
  tb::Frame frame;
  cv::Mat1b border;
  stereo::DisparityMap full;
  for (std::uint32_t seed = 1; seed < 40 && cv::countNonZero(border) == 0; ++seed) {
    scenegen::Params p;
    p.width = 61;
    p.height = 23;
    p.seed = seed;
    p.max_disparity = 15;
    const scenegen::Scene s = scenegen::generate(p);
    frame = tb::Frame{s.left, s.right, golden::computeBm(s.left, s.right, bm, golden::BmVoters::kValidRegion)};
    full = golden::computeBm(s.left, s.right, bm);
    cv::Mat1b differs = (full.valid != frame.expected.valid) | ((full.value != frame.expected.value) & full.valid);
    border = differs;
  }
  const int border_pixels = cv::countNonZero(border);
  ASSERT_GT(border_pixels, 0);

  const Scored exact = score(config, frame, frame.expected);
  EXPECT_TRUE(exact.passed);
  EXPECT_EQ(exact.unexplained, 0);
  EXPECT_EQ(exact.border, border_pixels);
  EXPECT_EQ(exact.mismatches, border_pixels);

  // One valid pixel outside the border-vote set changed: unexplained, the frame fails.
  stereo::DisparityMap wrong = frame.expected;
  wrong.value = frame.expected.value.clone();
  bool changed = false;
  for (int y = 0; y < wrong.value.rows && !changed; ++y)
    for (int x = 0; x < wrong.value.cols && !changed; ++x)
      if (wrong.valid(y, x) && !border(y, x)) {
        wrong.value(y, x) = static_cast<std::int16_t>(wrong.value(y, x) + 1);
        changed = true;
      }
  ASSERT_TRUE(changed);
  const Scored one_off = score(config, frame, wrong);
  EXPECT_FALSE(one_off.passed);
  EXPECT_EQ(one_off.unexplained, 1);

  // cv::StereoBM's own answer: right at the border-vote pixels, but not what this hardware can compute.
  const Scored as_opencv = score(config, frame, full);
  EXPECT_FALSE(as_opencv.passed);
  EXPECT_EQ(as_opencv.unexplained, border_pixels);
}

}  // namespace
