// stereo::openScene on generated folders of every layout it reads beyond openMiddleburyFolder's own tests: KITTI
// 2012 and 2015 (frame choice, 16-bit ground truth / 256, disp_noc as the mask), Middlebury 2014 full-size
// (disp0.pfm), the error for an unknown folder; the published mask, the mask kind from a file's name, the
// disparity count a scene implies; KITTI's D1 and bad-3 px in the metrics.
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "stereo/errors.hpp"
#include "stereo/ground_truth.hpp"
#include "stereo/metrics.hpp"
#include "stereo/pfm.hpp"
#include "stereo/scenes.hpp"
#include "test_support.hpp"

namespace {

using stereo_test::TempDir;
using stereo_test::writeImage;
namespace fs = std::filesystem;

// A KITTI-like frame: grey or colour images, ground truth 16-bit (disparity x 256) with a hole (0 = none).
void writeKittiFrame(const fs::path& root, const char* left, const char* right, const char* gt, const char* noc,
                     const std::string& id, double disparity, bool colour) {
  cv::Mat1b grey(8, 40);
  cv::randu(grey, 0, 255);
  cv::Mat image = grey;
  if (colour) cv::cvtColor(grey, image, cv::COLOR_GRAY2BGR);
  writeImage(root / left / (id + ".png"), image);
  writeImage(root / right / (id + ".png"), image);
  if (gt == nullptr) return;
  cv::Mat1w truth(8, 40, static_cast<unsigned short>(disparity * 256.0));
  truth(0, 0) = 0;
  writeImage(root / gt / (id + ".png"), truth);
  truth(1, 1) = 0;  // occluded: in disp_occ, not in disp_noc
  writeImage(root / noc / (id + ".png"), truth);
}

void makeFolders(const fs::path& root, std::initializer_list<const char*> names) {
  for (const char* n : names) fs::create_directories(root / n);
}

TEST(SceneFolders, Kitti2012TakesTheFirstFrameWithGroundTruthAndDividesBy256) {
  TempDir dir;
  const fs::path root = dir.sub("training");
  makeFolders(root, {"image_0", "image_1", "disp_occ", "disp_noc"});
  writeKittiFrame(root, "image_0", "image_1", nullptr, nullptr, "000000_11", 0, false);  // no ground truth
  writeKittiFrame(root, "image_0", "image_1", "disp_occ", "disp_noc", "000000_10", 37.5, false);
  writeKittiFrame(root, "image_0", "image_1", "disp_occ", "disp_noc", "000001_10", 70.25, false);
  const stereo::Scene s = stereo::openScene(root.string());
  EXPECT_EQ(s.layout, "kitti");
  EXPECT_EQ(s.set, "KITTI 2012");
  EXPECT_EQ(s.frame_id, "000000_10");
  EXPECT_EQ(s.name, "training/000000_10");
  EXPECT_EQ(s.left, (root / "image_0" / "000000_10.png").string());
  EXPECT_EQ(s.right, (root / "image_1" / "000000_10.png").string());
  EXPECT_EQ(s.gt, (root / "disp_occ" / "000000_10.png").string());
  EXPECT_EQ(s.gt_scale, 256.0);
  EXPECT_DOUBLE_EQ(s.max_disp_px, 37.5);
  EXPECT_EQ(s.num_disparities, 48);
  const std::optional<stereo::SceneMask> mask = stereo::publishedMask(s);
  ASSERT_TRUE(mask.has_value());
  EXPECT_EQ(mask->path, (root / "disp_noc" / "000000_10.png").string());
  EXPECT_EQ(mask->kind, stereo::MaskKind::kKnownDisparity);
  const cv::Mat1b region = stereo::loadMask(mask->path, mask->kind);
  EXPECT_EQ(region(0, 0), 0);
  EXPECT_EQ(region(1, 1), 0);
  EXPECT_EQ(region(2, 2), 255);
  const stereo::GroundTruth truth = stereo::loadGroundTruth(s.gt, s.gt_scale);
  EXPECT_FLOAT_EQ(truth.disparity(3, 3), 37.5f);
  EXPECT_EQ(truth.known(0, 0), 0);
  EXPECT_EQ(truth.known(1, 1), 255);  // occluded pixels have ground truth in disp_occ

  stereo::SceneRequest second;
  second.frame_id = "000001_10";
  EXPECT_DOUBLE_EQ(stereo::openScene(root.string(), second).max_disp_px, 70.25);
  stereo::SceneRequest missing;
  missing.frame_id = "000009_10";
  try {
    stereo::openScene(root.string(), missing);
    FAIL() << "an absent frame must be an InputError";
  } catch (const stereo::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no frame '000009_10'"), std::string::npos) << e.what();
  }
}

TEST(SceneFolders, Kitti2015ReadsColourImage2And3) {
  TempDir dir;
  const fs::path root = dir.sub("kitti15");
  makeFolders(root, {"image_2", "image_3", "disp_occ_0", "disp_noc_0"});
  writeKittiFrame(root, "image_2", "image_3", "disp_occ_0", "disp_noc_0", "000042_10", 12.0, true);
  const stereo::Scene s = stereo::openScene(root.string());
  EXPECT_EQ(s.set, "KITTI 2015");
  EXPECT_EQ(s.left, (root / "image_2" / "000042_10.png").string());
  EXPECT_EQ(s.gt, (root / "disp_occ_0" / "000042_10.png").string());
  EXPECT_EQ(s.nonocc_mask, (root / "disp_noc_0" / "000042_10.png").string());
  EXPECT_EQ(s.num_disparities, 16);
}

TEST(SceneFolders, Middlebury2014FullSizeDisp0AndUnknownFolders) {
  TempDir dir;
  const fs::path f = dir.sub("Piano-perfect");
  cv::Mat1b grey(6, 30, uchar{90});
  writeImage(f / "im0.png", grey);
  writeImage(f / "im1.png", grey);
  stereo::writePfm((f / "disp0.pfm").string(), cv::Mat1f(6, 30, 20.5f));
  const stereo::Scene s = stereo::openScene(f.string());
  EXPECT_EQ(s.set, "2014");
  EXPECT_EQ(s.layout, "middlebury");
  EXPECT_EQ(s.gt, (f / "disp0.pfm").string());
  EXPECT_EQ(s.num_disparities, 32);
  EXPECT_FALSE(stereo::publishedMask(s).has_value());

  const fs::path empty = dir.sub("holiday-photos");
  try {
    stereo::openScene(empty.string());
    FAIL() << "an unknown folder must be an InputError";
  } catch (const stereo::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("KITTI"), std::string::npos) << e.what();
  }
}

TEST(SceneFolders, DisparitiesRoundUpToTheModesStep) {
  stereo::Scene s;
  s.num_disparities = 80;
  EXPECT_EQ(stereo::sceneDisparities(s, 1, 64, 256), 80);
  EXPECT_EQ(stereo::sceneDisparities(s, 16, 64, 256), 80);
  EXPECT_EQ(stereo::sceneDisparities(s, 32, 64, 256), 96);  // P = 32 SAD units
  s.num_disparities = 304;                                     // beyond the hardware's 256
  EXPECT_EQ(stereo::sceneDisparities(s, 16, 64, 256), 256);
  s.num_disparities = 0;                                       // the scene does not tell
  EXPECT_EQ(stereo::sceneDisparities(s, 16, 64, 256), 64);
}

TEST(SceneFolders, MaskKindFromTheFilesName) {
  using K = stereo::MaskKind;
  EXPECT_EQ(stereo::maskKindFromName("teddy/nonocc.png"), K::kNonOccluded);
  EXPECT_EQ(stereo::maskKindFromName("teddy/all.png"), K::kAll);
  EXPECT_EQ(stereo::maskKindFromName("teddy/disc.png"), K::kDiscontinuity);
  EXPECT_EQ(stereo::maskKindFromName("Adirondack/mask0nocc.png"), K::kMask0Nocc);
  EXPECT_EQ(stereo::maskKindFromName("training/disp_noc/000000_10.png"), K::kKnownDisparity);
  EXPECT_EQ(stereo::maskKindFromName("training/disp_occ_0/000000_10.png"), K::kKnownDisparity);
  EXPECT_FALSE(stereo::maskKindFromName("mine/region.png").has_value());
}

TEST(SceneFolders, KittiD1NeedsThreePixelsAndFivePercent) {
  // Truth 10 and 100 px; errors 3.5 px (D1 and bad-3 at 10 px; bad-3 only at 100 px, 3.5 < 5 %), 2 px (neither).
  stereo::GroundTruth truth{cv::Mat1f(1, 4), cv::Mat1b(1, 4, uchar{255})};
  truth.disparity << 10.f, 100.f, 10.f, 100.f;
  cv::Mat1f estimate(1, 4);
  estimate << 13.5f, 103.5f, 12.f, 98.f;
  const stereo::Metrics m = stereo::evaluate(estimate, cv::Mat1b(1, 4, uchar{255}), truth);
  EXPECT_DOUBLE_EQ(m.bad3, 0.5);
  EXPECT_DOUBLE_EQ(m.d1, 0.25);
}

}  // namespace
