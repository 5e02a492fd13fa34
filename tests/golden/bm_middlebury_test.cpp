// The StereoBM-compatible golden model on every Middlebury scene of ../shared/middlebury: equal to cv::StereoBM at
// every pixel (disparities from scenes.tsv, StereoBM's defaults otherwise, and with window 9), and the accuracy
// of plain SAD (window 9) and of the two BM configurations recorded: bad 1 px / 2 px and coverage over the
// non-occluded mask (where the benchmark publishes one) and over all ground-truth pixels. Skips when the shared
// folder is absent.
#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "golden/bm.hpp"
#include "golden/opencv_bm.hpp"
#include "golden/sad.hpp"
#include "stereo/ground_truth.hpp"
#include "stereo/image_io.hpp"
#include "stereo/metrics.hpp"
#include "stereo/scenes.hpp"

namespace {

// The scenes of scenes.tsv; IndexListsExactlyTheseScenes keeps the list honest.
const std::vector<std::string>& sceneNames() {
  static const std::vector<std::string> names = {"tsukuba", "venus", "teddy", "cones", "Art",
                                                 "Aloe", "Baby1", "Adirondack-Q", "Motorcycle-Q"};
  return names;
}

std::vector<stereo::Scene> sharedScenes() {
  const std::optional<std::string> dir = stereo::findSharedMiddlebury();
  return dir ? stereo::readSceneIndex(*dir + "/scenes.tsv") : std::vector<stereo::Scene>();
}

TEST(BmMiddlebury, IndexListsExactlyTheseScenes) {
  if (!stereo::findSharedMiddlebury()) GTEST_SKIP() << "no shared Middlebury folder";
  std::vector<std::string> indexed;
  for (const stereo::Scene& s : sharedScenes()) indexed.push_back(s.name);
  EXPECT_EQ(indexed, sceneNames());
}

// The non-occluded mask as 255 = evaluated, or empty when the scene has none.
cv::Mat1b nonOccludedMask(const stereo::Scene& scene) {
  if (scene.nonocc_mask.empty()) return cv::Mat1b();
  return stereo::loadMask(scene.nonocc_mask,
                          scene.mask_kind == "2014" ? stereo::MaskKind::kMask0Nocc : stereo::MaskKind::kNonOccluded);
}

// A row: the scores over the non-occluded mask (masked) and over every ground-truth pixel (all).
using Row = stereo::Scores;
using stereo::score;

// One markdown table row: scene | model | nonocc bad1, bad2, coverage | all bad1, bad2, coverage.
void printRow(const std::string& scene, const std::string& model, const Row& row) {
  auto cells = [](const std::optional<stereo::Metrics>& m) {
    char text[64];
    if (!m) return std::string("- | - | -");
    std::snprintf(text, sizeof text, "%.2f | %.2f | %.2f", 100.0 * m->bad1, 100.0 * m->bad2, 100.0 * m->coverage);
    return std::string(text);
  };
  std::printf("| %s | %s | %s | %s |\n", scene.c_str(), model.c_str(), cells(row.masked).c_str(),
              cells(row.all).c_str());
}

class BmMiddleburyScene : public ::testing::TestWithParam<std::string> {};

TEST_P(BmMiddleburyScene, EqualsStereoBMAndRecordsAccuracy) {
  if (!stereo::findSharedMiddlebury()) GTEST_SKIP() << "no shared Middlebury folder";
  const std::vector<stereo::Scene> scenes = sharedScenes();
  const auto found = std::find_if(scenes.begin(), scenes.end(),
                                  [&](const stereo::Scene& s) { return s.name == GetParam(); });
  ASSERT_NE(found, scenes.end()) << GetParam() << " is not in scenes.tsv";
  const stereo::Scene& scene = *found;
  ASSERT_GT(scene.num_disparities, 0);

  const cv::Mat1b left = stereo::loadGray(scene.left), right = stereo::loadGray(scene.right);
  const stereo::GroundTruth truth = stereo::loadGroundTruth(scene.gt, scene.gt_scale);
  const cv::Mat1b nonocc = nonOccludedMask(scene);
  const int disparities = scene.num_disparities;

  const Row sad = score(golden::computeSad(left, right, {9, disparities}), truth, nonocc);
  printRow(scene.name, "sad w9", sad);
  RecordProperty("sad_w9_bad1_all", std::to_string(100.0 * sad.all.bad1));

  for (const int window : {21, 9}) {
    stereo::BmConfig config;  // StereoBM::create()'s defaults ...
    config.sad = {window, disparities};  // ... with the scene's disparity count
    const stereo::DisparityMap model = golden::computeBm(left, right, config);
    const golden::BmResult opencv = golden::runStereoBM(left, right, golden::toBmParams(config));
    const std::string name = "opencv-bm w" + std::to_string(window) + (window == 21 ? " (defaults)" : "");
    EXPECT_EQ(cv::countNonZero(model.value != opencv.map.value), 0) << scene.name << " " << config.describe();
    const Row row = score(model, truth, nonocc);
    printRow(scene.name, name, row);
    RecordProperty("bm_w" + std::to_string(window) + "_bad1_all", std::to_string(100.0 * row.all.bad1));
    // The model keeps pixels and its accuracy is in the range of a block matcher (a broken model scores far worse).
    EXPECT_GT(row.all.coverage, 0.3) << name;
    EXPECT_LT(row.all.bad2, 0.5) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, BmMiddleburyScene, ::testing::ValuesIn(sceneNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
