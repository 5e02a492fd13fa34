// The evaluation library on the real Middlebury data in ../shared/middlebury: every indexed scene loads and
// is consistent with scenes.tsv, folder recognition reproduces the index, and the derived occlusion mask is
// close to the published one. Skips when the shared folder is absent.
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "stereo/ground_truth.hpp"
#include "stereo/image_io.hpp"
#include "stereo/scenes.hpp"

namespace {

namespace fs = std::filesystem;

class SharedMiddlebury : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::optional<std::string> dir = stereo::findSharedMiddlebury();
    if (!dir) GTEST_SKIP() << "../shared/middlebury not found (set STEREO_MIDDLEBURY_DIR)";
    dir_ = *dir;
    scenes_ = stereo::readSceneIndex((fs::path(dir_) / "scenes.tsv").string());
  }

  const stereo::Scene& scene(const std::string& name) const {
    for (const stereo::Scene& s : scenes_) {
      if (s.name == name) return s;
    }
    throw std::runtime_error("scene " + name + " is not in scenes.tsv");
  }

  static double maxKnown(const stereo::GroundTruth& gt) {
    double max_disp = 0.0;
    cv::minMaxLoc(gt.disparity, nullptr, &max_disp, nullptr, nullptr, gt.known);
    return max_disp;
  }

  std::string dir_;
  std::vector<stereo::Scene> scenes_;
};

TEST_F(SharedMiddlebury, IndexCoversEverySceneFolder) {
  std::vector<std::string> folders;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    if (entry.is_directory()) folders.push_back(entry.path().filename().string());
  }
  ASSERT_FALSE(folders.empty());
  for (const std::string& folder : folders) EXPECT_NO_THROW(scene(folder)) << folder;
  EXPECT_EQ(scenes_.size(), folders.size());
}

TEST_F(SharedMiddlebury, EverySceneLoadsWithPlausibleGroundTruth) {
  for (const stereo::Scene& s : scenes_) {
    SCOPED_TRACE(s.name);
    const cv::Mat1b left = stereo::loadGray(s.left);
    const cv::Mat1b right = stereo::loadGray(s.right);
    ASSERT_FALSE(s.gt.empty());
    const stereo::GroundTruth gt = stereo::loadGroundTruth(s.gt, s.gt_scale);
    ASSERT_EQ(left.size(), right.size());
    ASSERT_EQ(gt.disparity.size(), left.size());
    ASSERT_EQ(gt.known.size(), left.size());
    const double known_fraction = static_cast<double>(cv::countNonZero(gt.known)) / gt.known.total();
    const double max_disp = maxKnown(gt);
    std::cout << std::fixed << std::setprecision(3) << s.name << ": " << left.cols << "x" << left.rows
              << ", known " << 100.0 * known_fraction << " %, max " << max_disp << " px (index " << s.max_disp_px
              << ")\n";
    EXPECT_GT(known_fraction, 0.5);
    EXPECT_NEAR(max_disp, s.max_disp_px, 1.0);
    EXPECT_GE(s.num_disparities, max_disp);
    if (!s.gt_right.empty()) {
      const stereo::GroundTruth gt_right = stereo::loadGroundTruth(s.gt_right, s.gt_scale);
      EXPECT_EQ(gt_right.disparity.size(), left.size());
      EXPECT_NEAR(maxKnown(gt_right), max_disp, 2.0);
    }
  }
}

TEST_F(SharedMiddlebury, RightViewTruthIsFoundWherePublished) {
  for (const char* name : {"venus", "teddy", "cones", "Art", "Aloe", "Baby1"})
    EXPECT_FALSE(scene(name).gt_right.empty()) << name;
  EXPECT_TRUE(scene("tsukuba").gt_right.empty());
}

TEST_F(SharedMiddlebury, MasksLoadWithTheImageSize) {
  int masks = 0;
  for (const stereo::Scene& s : scenes_) {
    SCOPED_TRACE(s.name);
    const cv::Size size = stereo::loadGray(s.left).size();
    const auto check = [&](const std::string& path, stereo::MaskKind kind) {
      if (path.empty()) return;
      const cv::Mat1b mask = stereo::loadMask(path, kind);
      EXPECT_EQ(mask.size(), size) << path;
      EXPECT_GT(cv::countNonZero(mask), 0) << path;
      ++masks;
    };
    if (s.mask_kind == "2014") {
      check(s.nonocc_mask, stereo::MaskKind::kMask0Nocc);
    } else if (s.mask_kind == "2003") {
      check(s.nonocc_mask, stereo::MaskKind::kNonOccluded);
      check(s.all_mask, stereo::MaskKind::kAll);
      check(s.disc_mask, stereo::MaskKind::kDiscontinuity);
    } else {
      EXPECT_TRUE(s.nonocc_mask.empty() && s.all_mask.empty() && s.disc_mask.empty());
    }
  }
  EXPECT_GT(masks, 0);
}

// The Middlebury PFM scale field is -1/255; read as a multiplier, Adirondack's disparities would reach ~16,000.
TEST_F(SharedMiddlebury, AdirondackPfmTruthIsInPixels) {
  const stereo::Scene& s = scene("Adirondack-Q");
  const double max_disp = maxKnown(stereo::loadGroundTruth(s.gt, s.gt_scale));
  std::cout << "Adirondack-Q max disparity " << max_disp << " px\n";
  EXPECT_GT(max_disp, 60.0);
  EXPECT_LT(max_disp, 66.0);
}

TEST_F(SharedMiddlebury, FolderRecognitionReproducesTheIndex) {
  for (const stereo::Scene& indexed : scenes_) {
    SCOPED_TRACE(indexed.name);
    const stereo::Scene found = stereo::openMiddleburyFolder((fs::path(dir_) / indexed.name).string());
    EXPECT_EQ(found.name, indexed.name);
    EXPECT_EQ(found.gt_scale, indexed.gt_scale);
    EXPECT_EQ(fs::path(found.left).filename(), fs::path(indexed.left).filename());
    EXPECT_EQ(fs::path(found.right).filename(), fs::path(indexed.right).filename());
    EXPECT_EQ(fs::path(found.gt).filename(), fs::path(indexed.gt).filename());
    EXPECT_EQ(fs::path(found.gt_right).filename(), fs::path(indexed.gt_right).filename());
    EXPECT_EQ(found.mask_kind, indexed.mask_kind);
    EXPECT_EQ(fs::path(found.nonocc_mask).filename(), fs::path(indexed.nonocc_mask).filename());
    EXPECT_NEAR(found.max_disp_px, indexed.max_disp_px, 0.01);
    if (indexed.mask_kind == "2014") {
      // MiddEval3's calib.txt ndisp is wider than the index's "next multiple of 16 above the truth".
      EXPECT_GE(found.num_disparities, indexed.num_disparities);
    } else {
      EXPECT_EQ(found.num_disparities, indexed.num_disparities);
    }
  }
}

// Fraction of pixels on which the derived non-occlusion mask and the published nonocc.png agree.
double agreementWithPublished(const stereo::Scene& s) {
  const stereo::GroundTruth left = stereo::loadGroundTruth(s.gt, s.gt_scale);
  const stereo::GroundTruth right = stereo::loadGroundTruth(s.gt_right, s.gt_scale);
  const cv::Mat1b derived = stereo::deriveNonOccludedMask(left, right);
  const cv::Mat1b published = stereo::loadMask(s.nonocc_mask, stereo::MaskKind::kNonOccluded);
  const cv::Mat1b differ = (derived != 0) != (published != 0);
  return 1.0 - static_cast<double>(cv::countNonZero(differ)) / differ.total();
}

// Measured with tolerance 1 px: teddy 98.95 %, cones 98.59 %, venus 92.06 %. Venus's published mask also
// leaves out a 10-pixel border, which the occlusion rule knows nothing about; that border is nearly all of its
// disagreement. The bounds sit just below the measurements.
TEST_F(SharedMiddlebury, DerivedNonOcclusionMatchesPublishedMask) {
  struct Expectation {
    const char* name;
    double min_agreement;
  };
  for (const Expectation& e : {Expectation{"teddy", 0.985}, Expectation{"cones", 0.98}, Expectation{"venus", 0.91}}) {
    const double agreement = agreementWithPublished(scene(e.name));
    std::cout << e.name << ": derived non-occlusion agrees with nonocc.png on " << std::fixed << std::setprecision(2)
              << 100.0 * agreement << " % of pixels\n";
    RecordProperty(std::string(e.name) + "_agreement_percent", std::to_string(100.0 * agreement));
    EXPECT_GE(agreement, e.min_agreement) << e.name;
  }
}

// The lookup the simulation and golden tests use to pick a scene: a listed scene with its files, an unlisted
// name nothing (so a test can skip only when the data really is absent).
TEST(SharedScene, FindsListedScenesOnly) {
  if (!stereo::findSharedMiddlebury()) GTEST_SKIP() << "no ../shared/middlebury";
  const std::optional<stereo::Scene> teddy = stereo::findSharedScene("teddy");
  ASSERT_TRUE(teddy.has_value());
  EXPECT_EQ(teddy->name, "teddy");
  EXPECT_TRUE(fs::exists(teddy->left));
  EXPECT_TRUE(fs::exists(teddy->gt));
  EXPECT_EQ(teddy->num_disparities, 64);
  EXPECT_FALSE(stereo::findSharedScene("no-such-scene").has_value());
}

}  // namespace
