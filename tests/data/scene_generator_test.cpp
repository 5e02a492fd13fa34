// Unit tests of the synthetic scene generator: determinism, exactness of the ground truth against the
// rendered images, occlusion masks, odd sizes, parameter checks, and that the project's loaders read what
// writeScene writes as a Middlebury 2014 folder.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "generator/scene_generator.hpp"
#include "stereo/errors.hpp"
#include "stereo/ground_truth.hpp"
#include "stereo/pfm.hpp"
#include "stereo/scenes.hpp"

namespace {

namespace fs = std::filesystem;

bool sameBytes(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  for (int y = 0; y < a.rows; ++y)
    if (std::memcmp(a.ptr(y), b.ptr(y), a.cols * a.elemSize()) != 0) return false;
  return true;
}

scenegen::Params integerParams() {
  scenegen::Params p;
  p.integer_disparities = true;
  return p;
}

// Pixels (x, y) on fronto-parallel surfaces that the mask calls non-occluded, with their integer disparity.
template <typename Visit>
void forEachNonOccludedFronto(const scenegen::Scene& s, Visit visit) {
  for (int y = 0; y < s.left.rows; ++y)
    for (int x = 0; x < s.left.cols; ++x) {
      if (s.nonocc(y, x) != 255) continue;
      if (!s.surfaces[s.labels_left(y, x)].plane.frontoParallel()) continue;
      visit(x, y, s.gt_left(y, x));
    }
}

TEST(SceneGenerator, SameSeedGivesIdenticalScene) {
  const scenegen::Scene a = scenegen::generate({}), b = scenegen::generate({});
  EXPECT_TRUE(sameBytes(a.left, b.left));
  EXPECT_TRUE(sameBytes(a.right, b.right));
  EXPECT_TRUE(sameBytes(a.gt_left, b.gt_left));
  EXPECT_TRUE(sameBytes(a.gt_right, b.gt_right));
  EXPECT_TRUE(sameBytes(a.nonocc, b.nonocc));
}

TEST(SceneGenerator, DifferentSeedGivesDifferentScene) {
  scenegen::Params other;
  other.seed = 2;
  const scenegen::Scene a = scenegen::generate({}), b = scenegen::generate(other);
  EXPECT_GT(cv::countNonZero(a.left != b.left), static_cast<int>(a.left.total() / 2));
  EXPECT_FALSE(sameBytes(a.gt_left, b.gt_left));
}

TEST(SceneGenerator, IntegerSceneRightImageIsExactShiftOfLeft) {
  const scenegen::Scene s = scenegen::generate(integerParams());
  int integer_nonocc = 0, equal = 0;
  for (int y = 0; y < s.left.rows; ++y)
    for (int x = 0; x < s.left.cols; ++x) {
      const float d = s.gt_left(y, x);
      ASSERT_EQ(d, std::floor(d)) << "non-integer disparity at " << x << "," << y;
      if (s.nonocc(y, x) != 255) continue;
      ++integer_nonocc;
      equal += s.left(y, x) == s.right(y, x - static_cast<int>(d));
    }
  EXPECT_GT(integer_nonocc, static_cast<int>(s.left.total() * 7 / 10));
  EXPECT_EQ(equal, integer_nonocc);
}

TEST(SceneGenerator, FrontoParallelLayersOfSlantedSceneAreExactShifts) {
  const scenegen::Scene s = scenegen::generate({});
  int counted = 0, equal = 0;
  forEachNonOccludedFronto(s, [&](int x, int y, float d) {
    ASSERT_EQ(d, std::floor(d));
    ++counted;
    equal += s.left(y, x) == s.right(y, x - static_cast<int>(d));
  });
  EXPECT_GT(counted, 1000);
  EXPECT_EQ(equal, counted);
}

TEST(SceneGenerator, GroundTruthIsThePlaneOfTheNearestSurface) {
  const scenegen::Scene s = scenegen::generate({});
  int slanted_pixels = 0;
  for (int y = 0; y < s.left.rows; ++y)
    for (int x = 0; x < s.left.cols; ++x) {
      const scenegen::Surface& own = s.surfaces[s.labels_left(y, x)];
      ASSERT_TRUE(own.contains(x, y));
      const double d = own.plane.at(x, y);
      ASSERT_EQ(s.gt_left(y, x), static_cast<float>(d)) << x << "," << y;
      if (!own.plane.frontoParallel()) ++slanted_pixels;
      for (const scenegen::Surface& other : s.surfaces) {
        if (!other.contains(x, y)) continue;
        ASSERT_LE(other.plane.at(x, y), d) << "a nearer surface is hidden at " << x << "," << y;
      }
    }
  EXPECT_GT(slanted_pixels, static_cast<int>(s.left.total() / 2));  // background and one layer are slanted
}

TEST(SceneGenerator, SlantedRightViewFollowsThePlane) {
  // Right pixel (xr, y) shows the surface point x with x - d(x, y) = xr, so gt_right = d there.
  const scenegen::Scene s = scenegen::generate({});
  int checked = 0;
  for (int y = 0; y < s.right.rows; ++y)
    for (int xr = 0; xr < s.right.cols; ++xr) {
      const scenegen::Plane& p = s.surfaces[s.labels_right(y, xr)].plane;
      const double d = s.gt_right(y, xr);
      const double x = xr + d;
      ASSERT_NEAR(p.at(x, y), d, 1e-4) << xr << "," << y;
      checked += !p.frontoParallel();
    }
  EXPECT_GT(checked, 1000);
}

TEST(SceneGenerator, MaskHasOnlyMiddlebury2014Values) {
  const scenegen::Scene s = scenegen::generate({});
  int occluded = 0;
  for (const std::uint8_t v : s.nonocc) {
    ASSERT_TRUE(v == 0 || v == 128 || v == 255) << int(v);
    occluded += v == 128;
  }
  EXPECT_GT(occluded, 0);
  EXPECT_LT(occluded, static_cast<int>(s.nonocc.total() / 4));
  // Every background disparity is positive, so column 0 always looks off the right image.
  for (int y = 0; y < s.nonocc.rows; ++y) EXPECT_EQ(s.nonocc(y, 0), 128);
}

TEST(SceneGenerator, OcclusionAgreesWithRightViewLabels) {
  // Integer scene: a left pixel is visible exactly when the right pixel it maps to shows the same surface.
  const scenegen::Scene s = scenegen::generate(integerParams());
  for (int y = 0; y < s.left.rows; ++y)
    for (int x = 0; x < s.left.cols; ++x) {
      const int xr = x - static_cast<int>(s.gt_left(y, x));
      const bool visible = xr >= 0 && s.labels_right(y, xr) == s.labels_left(y, x);
      ASSERT_EQ(s.nonocc(y, x), visible ? 255 : 128) << x << "," << y;
    }
}

TEST(SceneGenerator, RightGroundTruthConsistentWithLeft) {
  const scenegen::Scene s = scenegen::generate({});
  int checked = 0;
  forEachNonOccludedFronto(s, [&](int x, int y, float d) {
    ASSERT_NEAR(s.gt_right(y, x - static_cast<int>(d)), d, 1e-3) << x << "," << y;
    ++checked;
  });
  EXPECT_GT(checked, 1000);
}

TEST(SceneGenerator, OddSizesWork) {
  for (const cv::Size size : {cv::Size(150, 33), cv::Size(333, 97)}) {
    scenegen::Params p;
    p.width = size.width;
    p.height = size.height;
    const scenegen::Scene s = scenegen::generate(p);
    for (const cv::Mat* m : {static_cast<const cv::Mat*>(&s.left), static_cast<const cv::Mat*>(&s.right),
                             static_cast<const cv::Mat*>(&s.gt_left), static_cast<const cv::Mat*>(&s.gt_right),
                             static_cast<const cv::Mat*>(&s.nonocc)})
      EXPECT_EQ(m->size(), size);
    double lo = 0, hi = 0;
    cv::minMaxLoc(s.gt_left, &lo, &hi);
    EXPECT_GT(lo, 0.0);
    EXPECT_EQ(hi, p.max_disparity) << size;  // the nearest layer is fronto-parallel and never hidden
    EXPECT_GT(cv::countNonZero(s.nonocc == 255), static_cast<int>(s.nonocc.total() / 2)) << size;
  }
}

TEST(SceneGenerator, SadMatchingFindsTheTrueDisparity) {
  // The textures must make plain SAD unambiguous: 9x9 winner-take-all over 48 disparities finds the ground
  // truth (within 1 px) almost everywhere off occlusions; the misses sit at depth edges.
  const scenegen::Scene s = scenegen::generate({});
  const int r = 4, disparities = 48;
  int total = 0, good = 0;
  for (int y = r; y < s.left.rows - r; ++y)
    for (int x = disparities - 1 + r; x < s.left.cols - r; ++x) {
      if (s.nonocc(y, x) != 255) continue;
      int best_cost = -1, best_d = 0;
      for (int d = 0; d < disparities; ++d) {
        int cost = 0;
        for (int j = -r; j <= r; ++j)
          for (int i = -r; i <= r; ++i) cost += std::abs(s.left(y + j, x + i) - s.right(y + j, x + i - d));
        if (best_cost < 0 || cost < best_cost) {
          best_cost = cost;
          best_d = d;
        }
      }
      ++total;
      good += std::abs(best_d - s.gt_left(y, x)) <= 1.0f;
    }
  ASSERT_GT(total, 10000);
  EXPECT_GT(good, total * 95 / 100);
}

TEST(SceneGenerator, RejectsBadParameters) {
  const auto bad = [](auto edit) {
    scenegen::Params p;
    edit(p);
    return p;
  };
  EXPECT_THROW(scenegen::generate(bad([](scenegen::Params& p) { p.width = 0; })), stereo::InputError);
  EXPECT_THROW(scenegen::generate(bad([](scenegen::Params& p) { p.height = 3; })), stereo::InputError);
  EXPECT_THROW(scenegen::generate(bad([](scenegen::Params& p) { p.max_disparity = 0; })), stereo::InputError);
  EXPECT_THROW(scenegen::generate(bad([](scenegen::Params& p) { p.max_disparity = 320; })), stereo::InputError);
  EXPECT_THROW(scenegen::generate(bad([](scenegen::Params& p) { p.layers = -1; })), stereo::InputError);
  EXPECT_THROW(scenegen::generate(bad([](scenegen::Params& p) { p.slanted = 5; })), stereo::InputError);
  EXPECT_NO_THROW(scenegen::generate(bad([](scenegen::Params& p) { p.layers = 0, p.slanted = 0; })));
}

TEST(SceneGenerator, CalibTextFollowsMiddlebury2014) {
  const scenegen::Scene s = scenegen::generate({});
  const std::string text = scenegen::calibText(s);
  for (const char* line : {"width=320\n", "height=240\n", "ndisp=48\n", "isint=0\n", "vmax=40\n"})
    EXPECT_NE(text.find(line), std::string::npos) << line << " missing from\n" << text;
}

TEST(SceneGenerator, ProjectLoadersReadTheWrittenFolder) {
  scenegen::Params p;
  p.width = 150;
  p.height = 33;
  const scenegen::Scene s = scenegen::generate(p);
  const fs::path dir = fs::temp_directory_path() / ("scenegen_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  scenegen::writeScene(s, dir.string());

  const stereo::Scene found = stereo::openMiddleburyFolder(dir.string());
  EXPECT_EQ(found.mask_kind, "2014");
  EXPECT_EQ(fs::path(found.left).filename(), "im0.png");
  EXPECT_EQ(stereo::readCalibNdisp((dir / "calib.txt").string()), 48);
  const stereo::GroundTruth gt = stereo::loadGroundTruth((dir / "disp0GT.pfm").string(), 1.0);
  EXPECT_TRUE(sameBytes(gt.disparity, s.gt_left));
  EXPECT_EQ(cv::countNonZero(gt.known), static_cast<int>(s.gt_left.total()));
  EXPECT_TRUE(sameBytes(stereo::readPfm((dir / "disp1GT.pfm").string()), s.gt_right));
  const cv::Mat1b nonocc = stereo::loadMask((dir / "mask0nocc.png").string(), stereo::MaskKind::kMask0Nocc);
  EXPECT_EQ(cv::countNonZero(nonocc != (s.nonocc == 255)), 0);
  fs::remove_all(dir);
}

}  // namespace
