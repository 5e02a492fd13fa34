// The sanity checks on the real pairs of ../shared/middlebury: every scene opens with stereo::openScene and draws
// no warning in the right order at its own disparity count (so a user never sees a false alarm on them), and every
// swapped pair is recognised as swapped. Skips when the shared folder is absent.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "stereo/image_io.hpp"
#include "stereo/sanity.hpp"
#include "stereo/scenes.hpp"

namespace {

TEST(SanityMiddlebury, NoFalseAlarmOnTheSharedScenesAndEverySwappedPairSeen) {
  const std::optional<std::string> dir = stereo::findSharedMiddlebury();
  if (!dir) GTEST_SKIP() << "../shared/middlebury not found (set STEREO_MIDDLEBURY_DIR)";
  const std::vector<stereo::Scene> scenes = stereo::readSceneIndex(*dir + "/scenes.tsv");
  ASSERT_EQ(scenes.size(), 9u);
  for (const stereo::Scene& indexed : scenes) {
    const stereo::Scene s = stereo::openScene((std::filesystem::path(*dir) / indexed.name).string());
    const cv::Mat1b left = stereo::loadGray(s.left), right = stereo::loadGray(s.right);
    const stereo::GroundTruth truth = stereo::loadGroundTruth(s.gt, s.gt_scale);
    stereo::Warnings w(s.name, nullptr);
    stereo::checkGroundTruthRange(truth, s.num_disparities, left.cols, w);
    stereo::checkPairOrder(left, right, s.num_disparities, w);
    EXPECT_TRUE(w.empty()) << s.name << ": " << w.all().front().message;
    stereo::Warnings swapped(s.name, nullptr);
    stereo::checkPairOrder(right, left, s.num_disparities, swapped);
    EXPECT_TRUE(swapped.has("left_right_swapped")) << s.name;
  }
}

}  // namespace
