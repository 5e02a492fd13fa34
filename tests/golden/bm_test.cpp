// Unit tests of the StereoBM-compatible golden model (golden/bm.hpp) and its parameter type
// (stereo/bm_config.hpp): each stage against an independent formulation (OpenCV's filters, brute-force sums,
// hand-worked numbers), then the whole model against cv::StereoBM itself, single-threaded, CV_16S, every pixel
// equal (FILTERED included) over a grid of parameters on small random, tie-prone and synthetic-scene pairs.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "generator/scene_generator.hpp"
#include "golden/bm.hpp"
#include "golden/opencv_bm.hpp"
#include "golden/sad.hpp"
#include "stereo/bm_config.hpp"
#include "stereo/errors.hpp"
#include "test_images.hpp"

namespace {

using golden_test::Pair;
using golden_test::randomImage;

// ---- test pairs ----

// Right view = left view moved k pixels, both drawn from `levels` grey levels: few levels give prefiltered
// images with long runs of equal values, so equal window costs (ties) are common.
Pair fewLevelPair(cv::Size size, int k, int levels, std::uint64_t seed) {
  Pair p{randomImage(size, seed, levels), randomImage(size, seed + 1, levels)};
  p.left.colRange(k, size.width).copyTo(p.right.colRange(0, size.width - k));
  return p;
}

Pair scenePair(cv::Size size, int max_disparity, std::uint32_t seed) {
  scenegen::Params params;
  params.width = size.width;
  params.height = size.height;
  params.seed = seed;
  params.max_disparity = max_disparity;
  params.layers = 3;
  const scenegen::Scene scene = scenegen::generate(params);
  return {scene.left, scene.right};
}

struct NamedPair {
  std::string name;
  Pair pair;
};

// The image set of the comparison grid, for disparities D: independent random views (many rejections), a
// shifted random view, a few-level shifted view (ties) and a synthetic scene (smooth texture, occlusions).
std::vector<NamedPair> gridPairs(cv::Size size, int disparities, std::uint64_t seed) {
  const int shift = std::min(disparities - 3, 11);
  return {{"random", {randomImage(size, seed), randomImage(size, seed + 7)}},
          {"shifted", golden_test::shiftedPair(size, shift, seed + 1)},
          {"3-level", fewLevelPair(size, shift, 3, seed + 2)},
          {"scene", scenePair(size, disparities - 2, static_cast<std::uint32_t>(seed + 3))}};
}

std::string describe(const stereo::BmConfig& c, const cv::Mat& image, const std::string& pair) {
  return c.describe() + " on " + pair + " " + std::to_string(image.cols) + "x" + std::to_string(image.rows);
}

// Pixels whose CV_16S code differs between the model and cv::StereoBM (FILTERED = -16 compared too).
long long codeMismatches(const stereo::DisparityMap& model, const stereo::DisparityMap& opencv) {
  return cv::countNonZero(model.value != opencv.value);
}

stereo::BmConfig bmConfig(int window, int disparities) {
  stereo::BmConfig c;
  c.sad = {window, disparities};
  return c;
}

// Runs model and library on one pair, expects every code equal, and returns the library's map.
stereo::DisparityMap expectSameAsOpenCv(const Pair& pair, const stereo::BmConfig& config, const std::string& what) {
  const stereo::DisparityMap model = golden::computeBm(pair.left, pair.right, config);
  const golden::BmResult opencv = golden::runStereoBM(pair.left, pair.right, golden::toBmParams(config));
  EXPECT_EQ(model.frac_bits, 4);
  EXPECT_EQ(codeMismatches(model, opencv.map), 0) << what;
  EXPECT_EQ(cv::countNonZero(model.valid != opencv.map.valid), 0) << what;
  return opencv.map;
}

// ---- BmConfig ----

TEST(BmConfig, DefaultsAreStereoBMCreates) {
  const stereo::BmConfig c;
  const cv::Ptr<cv::StereoBM> bm = cv::StereoBM::create();
  EXPECT_EQ(c.sad.disparities, bm->getNumDisparities());
  EXPECT_EQ(c.sad.window, bm->getBlockSize());
  EXPECT_EQ(static_cast<int>(c.prefilter), bm->getPreFilterType());
  EXPECT_EQ(c.prefilter_cap, bm->getPreFilterCap());
  EXPECT_EQ(c.prefilter_size, bm->getPreFilterSize());
  EXPECT_EQ(c.texture_threshold, bm->getTextureThreshold());
  EXPECT_EQ(c.uniqueness_ratio, bm->getUniquenessRatio());
  EXPECT_EQ(c.disp12_max_diff, bm->getDisp12MaxDiff());
  EXPECT_EQ(c.speckle_window_size, bm->getSpeckleWindowSize());
  EXPECT_EQ(c.speckle_range, bm->getSpeckleRange());
  EXPECT_EQ(bm->getMinDisparity(), 0);
  EXPECT_EQ(static_cast<int>(stereo::BmPrefilter::kXSobel), cv::StereoBM::PREFILTER_XSOBEL);
  EXPECT_EQ(static_cast<int>(stereo::BmPrefilter::kNormalizedResponse), cv::StereoBM::PREFILTER_NORMALIZED_RESPONSE);
  EXPECT_NO_THROW(c.validate());
  EXPECT_FALSE(c.leftRightCheck());
  EXPECT_FALSE(c.speckleFilter());
  EXPECT_TRUE(c.openCvShortPath());
}

TEST(BmConfig, EachBadValueIsRejectedWithOneLineNamingIt) {
  struct Bad {
    std::function<void(stereo::BmConfig&)> change;
    const char* names;
  };
  const std::vector<Bad> bad = {
      {[](stereo::BmConfig& c) { c.sad.window = 8; }, "window"},
      {[](stereo::BmConfig& c) { c.sad.window = 3; }, "window"},
      {[](stereo::BmConfig& c) { c.sad.window = 33; }, "window"},  // the design's limit (31)
      {[](stereo::BmConfig& c) { c.sad.disparities = 24; }, "disparities"},
      {[](stereo::BmConfig& c) { c.sad.disparities = 0; }, "disparities"},
      {[](stereo::BmConfig& c) { c.sad.disparities = 272; }, "disparities"},  // the design's limit (256)
      {[](stereo::BmConfig& c) { c.prefilter = static_cast<stereo::BmPrefilter>(2); }, "prefilter"},
      {[](stereo::BmConfig& c) { c.prefilter_cap = 0; }, "prefilter-cap"},
      {[](stereo::BmConfig& c) { c.prefilter_cap = 64; }, "prefilter-cap"},
      {[](stereo::BmConfig& c) { c.prefilter_size = 4; }, "prefilter-size"},
      {[](stereo::BmConfig& c) { c.prefilter_size = 3; }, "prefilter-size"},
      {[](stereo::BmConfig& c) { c.prefilter_size = 257; }, "prefilter-size"},
      {[](stereo::BmConfig& c) { c.texture_threshold = -1; }, "texture-threshold"},
      {[](stereo::BmConfig& c) { c.uniqueness_ratio = -1; }, "uniqueness-ratio"},
  };
  for (const Bad& b : bad) {
    stereo::BmConfig c;
    b.change(c);
    try {
      c.validate();
      ADD_FAILURE() << "accepted a bad " << b.names;
    } catch (const stereo::ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(b.names), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
  // The post-step parameters accept any value (off below their thresholds), as OpenCV does.
  stereo::BmConfig c;
  c.disp12_max_diff = -5;
  c.speckle_window_size = -1;
  c.speckle_range = -1;
  EXPECT_NO_THROW(c.validate());
  EXPECT_FALSE(c.leftRightCheck());
  EXPECT_FALSE(c.speckleFilter());
}

TEST(BmConfig, FrameChecks) {
  const stereo::BmConfig c = bmConfig(21, 64);
  EXPECT_NO_THROW(c.validateFrame(85, 22));
  EXPECT_THROW(c.validateFrame(85, 21), stereo::ConfigError);  // window must be < height (SadConfig allows =)
  EXPECT_THROW(c.validateFrame(84, 40), stereo::ConfigError);  // narrower than disparities + window
  EXPECT_THROW(c.validateFrame(0, 0), stereo::ConfigError);
  stereo::BmConfig bad = c;
  bad.prefilter_cap = 0;
  EXPECT_THROW(bad.validateFrame(200, 100), stereo::ConfigError);  // validateFrame validates first
}

TEST(BmConfig, DerivedWidths) {
  stereo::BmConfig c = bmConfig(21, 64);
  EXPECT_EQ(c.maxPrefiltered(), 62u);
  EXPECT_EQ(c.prefilteredBits(), 6);
  EXPECT_EQ(c.maxCost(), 441u * 62u);  // 27342: fits OpenCV's 16-bit path
  EXPECT_EQ(c.costBits(), 15);
  EXPECT_EQ(c.columnCostBits(), 11);  // 21 * 62 = 1302
  EXPECT_EQ(c.maxTextureSum(), 441u * 31u);
  EXPECT_EQ(c.textureSumBits(), 14);
  EXPECT_EQ(c.disparityBits(), 6);
  EXPECT_EQ(c.outputBits(), 11);  // 16 * 63 + 8 = 1016 -> 10 bits + sign
  c.prefilter_cap = 63;
  EXPECT_EQ(c.prefilteredBits(), 7);
  EXPECT_FALSE(c.openCvShortPath());
  c.prefilter_cap = 31;
  c.sad.window = 23;
  EXPECT_FALSE(c.openCvShortPath());
}

TEST(BmConfig, DescribeMatchesTheRunnersParameters) {
  stereo::BmConfig c = bmConfig(9, 32);
  c.prefilter = stereo::BmPrefilter::kNormalizedResponse;
  c.prefilter_cap = 17;
  c.prefilter_size = 11;
  c.texture_threshold = 3;
  c.uniqueness_ratio = 4;
  c.disp12_max_diff = 2;
  c.speckle_window_size = 20;
  c.speckle_range = 16;
  EXPECT_EQ(golden::toBmParams(c).describe(), c.describe());
  EXPECT_NE(c.describe().find("preFilterType=NORMALIZED_RESPONSE"), std::string::npos);
}

// ---- Stage 1: prefilters ----

TEST(BmPrefilter, XSobelIsClippedSobelWithOpenCvsBorders) {
  for (const cv::Size size : {cv::Size(97, 41), cv::Size(60, 40)}) {
    for (const int cap : {1, 15, 31, 63}) {
      const cv::Mat1b image = randomImage(size, 3 + static_cast<std::uint64_t>(cap));
      const cv::Mat1b got = golden::prefilterXSobel(image, cap);
      cv::Mat1s sobel;  // reflect-101 rows and columns: the same rule for rows, columns are overridden below
      cv::Sobel(image, sobel, CV_16S, 1, 0, 3, 1.0, 0.0, cv::BORDER_REFLECT_101);
      const bool odd = size.height % 2 == 1;
      long long wrong = 0;
      for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
          const bool border = x == 0 || x == size.width - 1 || (odd && y == size.height - 1);
          const int want = border ? cap : std::clamp<int>(sobel(y, x), -cap, cap) + cap;
          wrong += got(y, x) != want;
        }
      EXPECT_EQ(wrong, 0) << size << " cap " << cap;
    }
  }
}

// Independent formulation of the normalized-response prefilter: sums over a replicate-padded copy.
cv::Mat1b normalizedReference(const cv::Mat1b& image, int size, int cap) {
  const int r = size / 2;
  cv::Mat1b padded;
  cv::copyMakeBorder(image, padded, r, r, r, r, cv::BORDER_REPLICATE);
  cv::Mat1i integral;
  cv::integral(padded, integral, CV_32S);
  const int g = size * size / 8, scale_s = (1024 + g) / (2 * g), scale_g = g * scale_s;
  cv::Mat1b out(image.size());
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const int box = integral(y + size, x + size) - integral(y, x + size) - integral(y + size, x) + integral(y, x);
      const int py = y + r, px = x + r;
      const int cross = 4 * padded(py, px) + padded(py, px - 1) + padded(py, px + 1) + padded(py - 1, px) +
                        padded(py + 1, px);
      const double val = std::floor((static_cast<double>(cross) * scale_g - static_cast<double>(box) * scale_s) / 1024);
      out(y, x) = static_cast<uchar>(std::clamp(static_cast<int>(val), -cap, cap) + cap);
    }
  return out;
}

TEST(BmPrefilter, NormalizedMatchesBoxAndCrossSums) {
  const cv::Mat1b image = randomImage({83, 37}, 11);
  for (const int size : {5, 9, 21, 33})
    for (const int cap : {1, 31, 63}) {
      const cv::Mat1b got = golden::prefilterNormalized(image, size, cap);
      EXPECT_EQ(cv::countNonZero(got != normalizedReference(image, size, cap)), 0) << "size " << size << " cap " << cap;
    }
  // From size 91 on, scale_s = (1024 + g) / (2 g) is 0 and the output is flat.
  EXPECT_EQ(cv::countNonZero(golden::prefilterNormalized(image, 91, 31) != 31), 0);
  EXPECT_GT(cv::countNonZero(golden::prefilterNormalized(image, 89, 31) != 31), 0);
}

// ---- Stages 2-5: cost, winner, checks, sub-pixel ----

TEST(BmStages, CostsAndTextureAreBruteForceWindowSums) {
  const stereo::BmConfig c = bmConfig(7, 16);
  const Pair pair = golden_test::shiftedPair({70, 23}, 5, 4);
  const golden::BmStages s = golden::computeBmStages(pair.left, pair.right, c);
  const cv::Mat1b& pl = s.prefiltered_left;
  const cv::Mat1b& pr = s.prefiltered_right;
  const int W = pl.cols, r = 3, D = 16;
  const cv::Rect searched = s.cost_volume.region();
  EXPECT_EQ(searched, cv::Rect(D - 1, r, W - (D - 1), 23 - 2 * r));
  long long checked = 0;
  for (int y = searched.y; y < searched.br().y; ++y)
    for (int x = searched.x; x < searched.br().x; ++x)
      for (int d = 0; d < D; ++d) {
        int cost = 0, texture = 0;
        for (int j = -r; j <= r; ++j)
          for (int i = -r; i <= r; ++i) {
            // Inside the valid region these are plain x + i and x + i - d; the margins clamp as OpenCV does.
            const int lu = std::clamp(x + i, 0, W - 1);
            const int ru = std::clamp(x + i, D - 1, W - 1) - d;
            cost += std::abs(pl(y + j, lu) - pr(y + j, ru));
            texture += std::abs(pl(y + j, lu) - c.prefilter_cap);
          }
        ASSERT_EQ(s.cost_volume.costs(x, y)[d], cost) << "x=" << x << " y=" << y << " d=" << d;
        ASSERT_EQ(s.texture_sum(y, x), texture) << "x=" << x << " y=" << y;
        ++checked;
      }
  EXPECT_EQ(checked, static_cast<long long>(searched.area()) * D);
  EXPECT_EQ(cv::countNonZero(s.texture_sum), searched.area());  // random texture: never 0 inside
}

TEST(BmStages, WinnerTiesGoToTheLargestDisparity) {
  EXPECT_EQ(golden::bestDisparity(std::vector<int>{3, 1, 1, 5, 1, 2}.data(), 6), 4);
  EXPECT_EQ(golden::bestDisparity(std::vector<int>{0, 0, 0, 0}.data(), 4), 3);
  EXPECT_EQ(golden::bestDisparity(std::vector<int>{0, 1, 1, 1}.data(), 4), 0);
  // Texture repeating every 8 columns: disparities 3 and 11 both cost 0; the model picks 11, as OpenCV.
  const Pair pair = golden_test::periodicPair({90, 31}, 8, 3, 6);
  stereo::BmConfig c = bmConfig(5, 16);
  c.texture_threshold = 0;
  c.uniqueness_ratio = 0;
  const golden::BmStages s = golden::computeBmStages(pair.left, pair.right, c);
  const cv::Mat1b region = golden::validRegion(pair.left.size(), c.sad);
  EXPECT_EQ(cv::countNonZero((s.winner.disparity != 11) & region), 0);
  expectSameAsOpenCv(pair, c, "periodic");
}

TEST(BmStages, UniquenessIgnoresTheWinnersNeighbours) {
  const std::vector<int> costs = {30, 20, 10, 11, 40, 12};
  EXPECT_TRUE(golden::isUnique(costs.data(), 6, 2, 0));    // ratio 0: off
  EXPECT_TRUE(golden::isUnique(costs.data(), 6, 2, 15));   // thresh 11: only the neighbours are <= 11
  EXPECT_FALSE(golden::isUnique(costs.data(), 6, 2, 20));  // thresh 12: disparity 5 is
  EXPECT_TRUE(golden::isUnique(costs.data(), 6, 2, 19));   // 10 + 10 * 19 / 100 = 11 (truncated)
}

TEST(BmStages, SubpixelArithmetic) {
  // den = p + n - 2 m + |p - n|; 256 (p - n) / den truncates toward zero.
  EXPECT_EQ(golden::subpixelFraction(10, 0, 13), -29);  // -768 / 26 = -29.5
  EXPECT_EQ(golden::subpixelFraction(13, 0, 10), 29);
  EXPECT_EQ(golden::subpixelFraction(7, 7, 7), 0);  // den 0
  EXPECT_EQ(golden::subpixelFraction(20, 10, 30), -64);
  EXPECT_EQ(golden::subpixelFraction(100, 0, 0), 128);  // the extreme: half a pixel
  // (256 d + frac + 15) >> 4.
  EXPECT_EQ(golden::encodeDisparity16(5, 0), 80);
  EXPECT_EQ(golden::encodeDisparity16(5, 1), 81);
  EXPECT_EQ(golden::encodeDisparity16(5, -15), 80);
  EXPECT_EQ(golden::encodeDisparity16(5, -16), 79);
  EXPECT_EQ(golden::encodeDisparity16(5, -128), 72);
  EXPECT_EQ(golden::encodeDisparity16(0, 0), 0);
  EXPECT_EQ(golden::encodeDisparity16(255, 128), 16 * 255 + 8);
}

TEST(BmStages, FlagsExplainTheMap) {
  stereo::BmConfig c = bmConfig(9, 32);
  c.texture_threshold = 200;
  c.uniqueness_ratio = 10;
  c.disp12_max_diff = 0;
  c.speckle_window_size = 6;
  c.speckle_range = 8;
  Pair pair = scenePair({130, 47}, 28, 5);
  // A flat patch in both views: no texture there.
  pair.left(cv::Rect(70, 12, 30, 20)).setTo(128);
  pair.right(cv::Rect(50, 12, 30, 20)).setTo(128);
  const golden::BmStages s = golden::computeBmStages(pair.left, pair.right, c);
  const cv::Mat1b region = golden::validRegion(pair.left.size(), c.sad);
  const cv::Rect searched = s.cost_volume.region();
  long long counts[6] = {};
  for (int y = 0; y < s.flags.rows; ++y)
    for (int x = 0; x < s.flags.cols; ++x) {
      const int f = s.flags(y, x);
      for (int bit = 0; bit < 6; ++bit) counts[bit] += (f >> bit) & 1;
      ASSERT_EQ((f & golden::kBmSearched) != 0, searched.contains({x, y}));
      ASSERT_EQ((f & golden::kBmInValidRegion) != 0, region(y, x) != 0);
      if (f & golden::kBmSearched) {
        ASSERT_EQ((f & golden::kBmLowTexture) != 0, s.texture_sum(y, x) < 200);
        ASSERT_EQ(s.winner.cost(y, x), s.cost_volume.costs(x, y)[s.winner.disparity(y, x)]);
      }
      const bool valid = (f & golden::kBmInValidRegion) &&
                         !(f & (golden::kBmLowTexture | golden::kBmNotUnique | golden::kBmLeftRightMismatch |
                                golden::kBmSpeckle));
      ASSERT_EQ(s.map.valid(y, x) != 0, valid) << "x=" << x << " y=" << y;
      ASSERT_EQ(s.map.value(y, x), valid ? s.code(y, x) : -16);
    }
  // Every rejection kind happened somewhere, so each rule above was exercised.
  for (int bit = 2; bit < 6; ++bit) EXPECT_GT(counts[bit], 0) << "flag bit " << bit << " never set";
  EXPECT_GT(cv::countNonZero(s.map.valid), 0);
}

TEST(BmModel, BadInputs) {
  const stereo::BmConfig c = bmConfig(9, 16);
  const cv::Mat1b a = randomImage({90, 30}, 1), b = randomImage({91, 30}, 2);
  EXPECT_THROW(golden::computeBm(a, b, c), stereo::InputError);
  EXPECT_THROW(golden::computeBm(cv::Mat1b(), a, c), stereo::InputError);
  EXPECT_THROW(golden::computeBm(a, a, bmConfig(9, 24)), stereo::ConfigError);
  EXPECT_THROW(golden::computeBm(a, a, bmConfig(31, 16)), stereo::ConfigError);  // 31 >= height 30
  EXPECT_THROW(golden::computeBm(a, a, bmConfig(9, 96)), stereo::ConfigError);   // 90 < 96 + 9
}

// ---- The whole model against cv::StereoBM ----

struct GridCase {
  int window, disparities;
};

void PrintTo(const GridCase& g, std::ostream* os) { *os << "w" << g.window << "_d" << g.disparities; }

class BmVersusOpenCv : public ::testing::TestWithParam<GridCase> {};

// texture {0, 10} x uniqueness {0, 15} x cap {31, 63} on odd and even heights, four kinds of pair. cap 63 (and
// window > 21) runs OpenCV's 32-bit path, cap 31 with window <= 21 its 16-bit path.
TEST_P(BmVersusOpenCv, EveryCodeEqualXSobel) {
  const GridCase g = GetParam();
  long long runs = 0, rejected_in_region = 0, fractional = 0;
  for (const cv::Size size : {cv::Size(97, 41), cv::Size(120, 56)}) {
    const std::vector<NamedPair> pairs = gridPairs(size, g.disparities, 100u + static_cast<std::uint64_t>(size.height));
    const cv::Mat1b region = golden::validRegion(size, {g.window, g.disparities});
    for (const int texture : {0, 10})
      for (const int uniqueness : {0, 15})
        for (const int cap : {31, 63})
          for (const NamedPair& p : pairs) {
            stereo::BmConfig c = bmConfig(g.window, g.disparities);
            c.texture_threshold = texture;
            c.uniqueness_ratio = uniqueness;
            c.prefilter_cap = cap;
            const stereo::DisparityMap opencv = expectSameAsOpenCv(p.pair, c, describe(c, p.pair.left, p.name));
            rejected_in_region += cv::countNonZero(region & ~opencv.valid);
            fractional += cv::countNonZero(opencv.valid & ((opencv.value & 15) != 0));
            ++runs;
          }
  }
  EXPECT_EQ(runs, 2 * 2 * 2 * 2 * 4);
  EXPECT_GT(rejected_in_region, 0);  // texture / uniqueness rejections were compared too
  EXPECT_GT(fractional, 0);          // and sub-pixel codes
}

TEST_P(BmVersusOpenCv, EveryCodeEqualNormalizedPrefilter) {
  const GridCase g = GetParam();
  const cv::Size size(101, 43);
  const std::vector<NamedPair> pairs = gridPairs(size, g.disparities, 300);
  for (const int prefilter_size : {5, 9, 21, 41})
    for (const int cap : {31, 63})
      for (const NamedPair& p : pairs) {
        stereo::BmConfig c = bmConfig(g.window, g.disparities);
        c.prefilter = stereo::BmPrefilter::kNormalizedResponse;
        c.prefilter_size = prefilter_size;
        c.prefilter_cap = cap;
        expectSameAsOpenCv(p.pair, c, describe(c, p.pair.left, p.name));
      }
}

INSTANTIATE_TEST_SUITE_P(Grid, BmVersusOpenCv,
                         ::testing::Values(GridCase{5, 16}, GridCase{7, 16}, GridCase{9, 16}, GridCase{21, 16},
                                           GridCase{5, 64}, GridCase{7, 64}, GridCase{9, 64}, GridCase{21, 64}),
                         [](const ::testing::TestParamInfo<GridCase>& info) {
                           return "w" + std::to_string(info.param.window) + "_d" +
                                  std::to_string(info.param.disparities);
                         });

TEST(BmVersusOpenCvDefaults, LargerScenes) {
  // StereoBM::create()'s parameters (window 21, 64 disparities, texture 10, uniqueness 15) on larger scenes.
  for (const cv::Size size : {cv::Size(200, 121), cv::Size(161, 90)})
    for (std::uint32_t seed : {1u, 2u}) {
      const Pair pair = scenePair(size, 60, seed);
      expectSameAsOpenCv(pair, stereo::BmConfig(), describe(stereo::BmConfig(), pair.left, "scene"));
    }
}

// The left-right check on OpenCV's 16-bit path (cap <= 31, window <= 21), the only path where OpenCV computes it
// from valid costs (bug 1).
TEST(BmLeftRight, EqualsOpenCvOnTheShortPath) {
  long long rejected_by_check = 0;
  for (const GridCase g : {GridCase{5, 16}, GridCase{9, 16}, GridCase{9, 64}, GridCase{21, 32}})
    for (const int max_diff : {0, 1, 3})
      for (const int cap : {15, 31}) {
        const cv::Size size(113, 45);
        for (const NamedPair& p : gridPairs(size, g.disparities, 500u + static_cast<std::uint64_t>(cap))) {
          stereo::BmConfig c = bmConfig(g.window, g.disparities);
          c.prefilter_cap = cap;
          c.uniqueness_ratio = 0;
          c.disp12_max_diff = max_diff;
          ASSERT_TRUE(c.openCvShortPath());
          const stereo::DisparityMap opencv = expectSameAsOpenCv(p.pair, c, describe(c, p.pair.left, p.name));
          stereo::BmConfig off = c;
          off.disp12_max_diff = -1;
          rejected_by_check +=
              cv::countNonZero(golden::computeBm(p.pair.left, p.pair.right, off).valid & ~opencv.valid);
        }
      }
  EXPECT_GT(rejected_by_check, 0);
}

TEST(BmLeftRight, OnlyRemovesPixelsOnEitherPath) {
  // Bug 1 is not reproduced: on the 32-bit path the model's check is the same rule on the true costs, so it can
  // only remove pixels, and removes the same ones whatever the thread count.
  const Pair pair = scenePair({120, 50}, 30, 9);
  stereo::BmConfig c = bmConfig(23, 32);
  c.prefilter_cap = 63;
  ASSERT_FALSE(c.openCvShortPath());
  const stereo::DisparityMap off = golden::computeBm(pair.left, pair.right, c);
  c.disp12_max_diff = 0;
  const golden::BmStages on = golden::computeBmStages(pair.left, pair.right, c);
  EXPECT_EQ(cv::countNonZero(on.map.valid & ~off.valid), 0);
  const cv::Mat1b removed = off.valid & ~on.map.valid;
  EXPECT_GT(cv::countNonZero(removed), 0);
  const cv::Mat1b flagged = (on.flags & golden::kBmLeftRightMismatch) != 0;
  EXPECT_EQ(cv::countNonZero(removed != (flagged & off.valid)), 0);
}

TEST(BmLeftRight, HandWorkedRow) {
  // One row, D = 4: pixels at x = 4..7 with codes (1/16 px) and costs; x = 7 (code 48, 3 px) votes for column 4
  // and beats x = 5's vote there (cost 1 < 9): the right disparity at column 4 is 48.
  cv::Mat1s code(1, 9, short{0});
  cv::Mat1i cost(1, 9, 0);
  cv::Mat1b valid(1, 9, uchar{0});
  const int xs[] = {4, 5, 6, 7}, codes[] = {16, 16, 40, 48}, costs[] = {5, 9, 2, 1};
  for (int i = 0; i < 4; ++i) {
    code(0, xs[i]) = static_cast<short>(codes[i]);
    cost(0, xs[i]) = costs[i];
    valid(0, xs[i]) = 255;
  }
  // Votes: x=4 -> 3 (code 16); x=5 -> 4 (16, cost 9); x=6 -> 6 - 3 = 3 ((40+8)>>4 = 3; cost 2 < 5: wins column 3
  // with 40); x=7 -> 4 (48, cost 1 < 9: wins column 4).
  // Checks: x=4 code 16: columns 3 and 3 hold 40: |40 - 16| = 24 > 0 -> rejected.
  //         x=5 code 16: columns 4, 4 hold 48 -> rejected.
  //         x=6 code 40: floor 2 -> column 4 (48: |8| > 0), ceil 3 -> column 3 (40: agrees) -> kept.
  //         x=7 code 48: columns 4 and 4 hold 48 -> kept.
  const cv::Mat1b strict = golden::leftRightRejects(code, valid, cost, 4, 0);
  EXPECT_EQ(strict(0, 4), 255);
  EXPECT_EQ(strict(0, 5), 255);
  EXPECT_EQ(strict(0, 6), 0);
  EXPECT_EQ(strict(0, 7), 0);
  // A tolerance of 2 px (32) keeps x=4 (24 <= 32) and x=5 (32 <= 32).
  EXPECT_EQ(cv::countNonZero(golden::leftRightRejects(code, valid, cost, 4, 2)), 0);
}

// ---- Speckle filter ----

// cv::filterSpeckles through its generic code (given a buffer, it does not take the IPP path).
cv::Mat1s openCvSpeckles(cv::Mat1s map, int max_size, int max_diff) {
  cv::Mat buffer;
  cv::filterSpeckles(map, stereo::BmConfig::kFiltered, max_size, max_diff, buffer);
  return map;
}

TEST(BmSpeckle, EqualsFilterSpecklesOnRandomMaps) {
  long long removed = 0;
  cv::RNG rng(77);
  for (int trial = 0; trial < 20; ++trial) {
    // Patchy maps: values from a few levels, a fifth of the pixels FILTERED.
    cv::Mat1s map(37, 53);
    for (int y = 0; y < map.rows; ++y)
      for (int x = 0; x < map.cols; ++x)
        map(y, x) = rng.uniform(0, 5) == 0 ? stereo::BmConfig::kFiltered
                                           : static_cast<short>(16 * rng.uniform(0, 4) + rng.uniform(0, 3));
    const cv::Mat1b valid = map != stereo::BmConfig::kFiltered;
    for (const int max_size : {1, 4, 30})
      for (const int max_diff : {0, 2, 16}) {
        const cv::Mat1b rejects = golden::speckleRejects(map, valid, max_size, max_diff);
        cv::Mat1s ours = map.clone();
        ours.setTo(stereo::BmConfig::kFiltered, rejects);
        ASSERT_EQ(cv::countNonZero(ours != openCvSpeckles(map.clone(), max_size, max_diff)), 0)
            << "trial " << trial << " size " << max_size << " diff " << max_diff;
        removed += cv::countNonZero(rejects);
      }
  }
  EXPECT_GT(removed, 0);
}

TEST(BmSpeckle, PipelineEqualsOpenCv) {
  long long removed = 0;
  for (const int window_size : {4, 40})
    for (const int range : {0, 8, 32})
      for (const NamedPair& p : gridPairs({110, 47}, 32, 900)) {
        stereo::BmConfig c = bmConfig(9, 32);
        c.speckle_window_size = window_size;
        c.speckle_range = range;
        const stereo::DisparityMap opencv = expectSameAsOpenCv(p.pair, c, describe(c, p.pair.left, p.name));
        c.speckle_window_size = 0;
        removed += cv::countNonZero(golden::computeBm(p.pair.left, p.pair.right, c).valid & ~opencv.valid);
      }
  EXPECT_GT(removed, 0);
}

TEST(BmSpeckle, WithTheLeftRightCheck) {
  // Both post-steps at once, in OpenCV's order (check, column mask, then speckles).
  for (const NamedPair& p : gridPairs({110, 47}, 32, 950)) {
    stereo::BmConfig c = bmConfig(7, 32);
    c.disp12_max_diff = 1;
    c.speckle_window_size = 10;
    c.speckle_range = 16;
    expectSameAsOpenCv(p.pair, c, describe(c, p.pair.left, p.name));
  }
}

}  // namespace
