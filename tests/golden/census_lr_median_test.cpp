// Unit tests of the golden matching stages: the census transform and Hamming cost, the census valid region, the
// left-right check and the 3 x 3 median, each against an independent brute-force reference written here from the
// definitions (direct loops over the images, no code shared with golden/src), on random and constructed pairs
// (ties, textureless areas, an occlusion edge, c = 3 and 9, the largest window cost w^2 (c^2 - 1)), and the
// check and the median on hand-worked maps.
#include <algorithm>
#include <climits>
#include <cstdlib>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "golden/census.hpp"
#include "golden/consistency.hpp"
#include "golden/sad.hpp"
#include "stereo/config.hpp"
#include "stereo/errors.hpp"
#include "test_images.hpp"

namespace stereo {
// How GoogleTest prints the cost in a parameter tuple (found by argument-dependent lookup).
void PrintTo(CostFunction cost, std::ostream* os) { *os << (cost == CostFunction::kCensus ? "census" : "sad"); }
}  // namespace stereo

namespace {

using golden_test::randomImage;
using golden_test::shiftedPair;
using stereo::CostFunction;
using stereo::SadConfig;

SadConfig makeConfig(CostFunction cost, int window, int disparities, int c = 5, int lr = SadConfig::kOff,
                     int median = SadConfig::kOff) {
  SadConfig s;
  s.cost = cost;
  s.window = window;
  s.disparities = disparities;
  s.census_window = c;
  s.lr_check = lr;
  s.median = median;
  return s;
}

// ---- the reference: the definitions read literally ----

// Census bit of neighbour (dx, dy) of pixel (x, y): the neighbour is strictly darker than the centre.
int darker(const cv::Mat1b& img, int x, int y, int dx, int dy) { return img(y + dy, x + dx) < img(y, x) ? 1 : 0; }

// Per-pixel cost of left (x, y) against right (x - d, y).
int pixelCost(const cv::Mat1b& l, const cv::Mat1b& r, int x, int y, int d, const SadConfig& s) {
  if (!s.census()) return std::abs(int{l(y, x)} - int{r(y, x - d)});
  const int k = s.census_window / 2;
  int differ = 0;
  for (int dy = -k; dy <= k; ++dy)
    for (int dx = -k; dx <= k; ++dx)
      if (dx != 0 || dy != 0) differ += darker(l, x, y, dx, dy) != darker(r, x - d, y, dx, dy);
  return differ;
}

// Every stage of the definition, on its own loops: the window cost of each valid left pixel and disparity, the
// left winner, the right winner over left columns inside the valid region, the check and the median.
struct Reference {
  cv::Mat1s value;
  cv::Mat1b valid;
  long long region = 0, rejected = 0;
};

Reference reference(const cv::Mat1b& l, const cv::Mat1b& r, const SadConfig& s) {
  const int H = l.rows, W = l.cols, D = s.disparities;
  const int m = s.window / 2 + (s.census() ? s.census_window / 2 : 0);
  const int rad = s.window / 2;
  auto inRegion = [&](int x, int y) { return y >= m && y < H - m && x >= D - 1 + m && x < W - m; };
  // cost[(y * W + x) * D + d] for left pixels inside the region.
  std::vector<long> cost(static_cast<size_t>(H) * W * D, -1);
  auto at = [&](int x, int y, int d) -> long& { return cost[(static_cast<size_t>(y) * W + x) * D + d]; };
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (!inRegion(x, y)) continue;
      for (int d = 0; d < D; ++d) {
        long sum = 0;
        for (int j = -rad; j <= rad; ++j)
          for (int i = -rad; i <= rad; ++i) sum += pixelCost(l, r, x + i, y + j, d, s);
        at(x, y, d) = sum;
      }
    }
  Reference ref;
  ref.value = cv::Mat1s(l.size(), 0);
  ref.valid = cv::Mat1b(l.size(), 0);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (!inRegion(x, y)) continue;
      int best = 0;
      for (int d = 1; d < D; ++d)
        if (at(x, y, d) <= at(x, y, best)) best = d;
      ref.value(y, x) = static_cast<short>(best);
      ref.valid(y, x) = 255;
      ++ref.region;
    }
  if (s.lrCheck()) {
    cv::Mat1s checked = ref.value.clone();
    cv::Mat1b kept = ref.valid.clone();
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        if (!ref.valid(y, x)) continue;
        const int dl = ref.value(y, x), xr = x - dl;
        int dr = -1;
        long best = LONG_MAX;
        for (int d = 0; d < D; ++d)
          if (xr >= 0 && xr + d < W && inRegion(xr + d, y) && at(xr + d, y, d) <= best) {
            best = at(xr + d, y, d);
            dr = d;
          }
        if (dr < 0 || std::abs(dr - dl) > s.lr_check) {
          kept(y, x) = 0;
          checked(y, x) = 0;
          ++ref.rejected;
        }
      }
    ref.value = checked;
    ref.valid = kept;
  }
  if (s.medianFilter()) {
    cv::Mat1s filtered = ref.value.clone();
    for (int y = 1; y < H - 1; ++y)
      for (int x = 1; x < W - 1; ++x) {
        std::vector<int> nine;
        for (int j = -1; j <= 1; ++j)
          for (int i = -1; i <= 1; ++i)
            if (ref.valid(y + j, x + i)) nine.push_back(ref.value(y + j, x + i));
        if (nine.size() < 9) continue;
        std::sort(nine.begin(), nine.end());
        filtered(y, x) = static_cast<short>(nine[4]);
      }
    ref.value = filtered;
  }
  return ref;
}

void expectSameAsReference(const cv::Mat1b& l, const cv::Mat1b& r, const SadConfig& s, const std::string& what) {
  const Reference ref = reference(l, r, s);
  const golden::MatchResult got = golden::match(l, r, s);
  ASSERT_EQ(got.map.frac_bits, 0);
  EXPECT_EQ(got.region_pixels, ref.region) << what;
  EXPECT_EQ(got.lr_rejected, ref.rejected) << what;
  long long bad = 0;
  for (int y = 0; y < l.rows; ++y)
    for (int x = 0; x < l.cols; ++x) {
      const bool differ = got.map.valid(y, x) != ref.valid(y, x) || got.map.value(y, x) != ref.value(y, x);
      if (differ && bad++ < 5)
        ADD_FAILURE() << what << ": pixel (" << x << ", " << y << "): golden " << got.map.value(y, x) << "/"
                      << int{got.map.valid(y, x)} << ", reference " << ref.value(y, x) << "/" << int{ref.valid(y, x)};
    }
  EXPECT_EQ(bad, 0) << what;
}

// ---- stage: census transform ----

TEST(GoldenCensus, EveryBitFollowsTheDefinitionAndItsOrder) {
  for (int c : {3, 5, 9}) {
    const cv::Mat1b img = randomImage({21, 17}, 100 + c, 6);  // few levels: many equal neighbours (bit 0)
    const golden::CensusImage census = golden::censusTransform(img, c);
    ASSERT_EQ(census.bits, c * c - 1);
    const int k = c / 2;
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x) {
        const golden::CensusVector& v = census.at(y, x);
        const bool inside = y >= k && y < img.rows - k && x >= k && x < img.cols - k;
        if (!inside) {
          ASSERT_TRUE(v.none()) << "c=" << c << " border pixel (" << x << ", " << y << ")";
          continue;
        }
        for (int n = 0; n < c * c; ++n) {
          if (n == c * c / 2) continue;  // the centre
          const int bit = n < c * c / 2 ? n : n - 1;
          const int dy = n / c - k, dx = n % c - k;
          ASSERT_EQ(v[bit], img(y + dy, x + dx) < img(y, x)) << "c=" << c << " bit " << bit;
        }
        for (int bit = c * c - 1; bit < stereo::SadConfig::kMaxCensusBits; ++bit) ASSERT_FALSE(v[bit]);
      }
  }
}

TEST(GoldenCensus, HandWorked3x3VectorHasBitZeroTopLeft) {
  // Centre 50; neighbours in raster order 10 60 50 / 40 . 70 / 20 50 90: darker = 1 0 0 1 0 1 0 0.
  cv::Mat1b img = (cv::Mat1b(3, 3) << 10, 60, 50, 40, 50, 70, 20, 50, 90);
  const golden::CensusImage census = golden::censusTransform(img, 3);
  EXPECT_EQ(census.at(1, 1).to_ullong(), 0b00101001ull);
}

TEST(GoldenCensus, TextureAndBrightnessInvariance) {
  // A textureless image has no darker neighbour anywhere; a monotone brightness change keeps every vector.
  const golden::CensusImage flat = golden::censusTransform(cv::Mat1b(9, 9, uchar{77}), 5);
  for (const auto& v : flat.vectors) EXPECT_TRUE(v.none());
  const cv::Mat1b img = randomImage({16, 12}, 7, 100);
  cv::Mat1b brighter;
  img.convertTo(brighter, CV_8U, 2.0, 30.0);  // 2 v + 30 <= 228: strictly increasing, no clipping
  const golden::CensusImage a = golden::censusTransform(img, 7), b = golden::censusTransform(brighter, 7);
  EXPECT_EQ(a.vectors, b.vectors);
}

// ---- stage: Hamming cost ----

TEST(GoldenCensus, HammingDistanceCountsDifferingBitsAndIsZeroLeftOfD) {
  const cv::Mat1b l = randomImage({30, 14}, 11), r = randomImage({30, 14}, 12);
  const int c = 5, k = 2;
  const golden::CensusImage cl = golden::censusTransform(l, c), cr = golden::censusTransform(r, c);
  for (int d : {0, 3, 9}) {
    const cv::Mat1w h = golden::hammingDistance(cl, cr, d);
    for (int y = 0; y < l.rows; ++y)
      for (int x = 0; x < l.cols; ++x) {
        int expected = 0;
        const bool both_inside = x >= d && y >= k && y < l.rows - k && x >= k && x < l.cols - k && x - d >= k;
        if (both_inside) expected = pixelCost(l, r, x, y, d, makeConfig(CostFunction::kCensus, 3, 1, c));
        else if (x >= d) expected = static_cast<int>((cl.at(y, x) ^ cr.at(y, x - d)).count());
        ASSERT_EQ(h(y, x), expected) << "d=" << d << " (" << x << ", " << y << ")";
      }
  }
}

TEST(GoldenCensus, LargestWindowCostIsReachedExactly) {
  // w 31, c 9: w^2 (c^2 - 1) = 76,880. Left values differ within every 9 x 9 window (x + 9 y mod 256 takes 81
  // distinct values there), and right = 255 - left inverts every comparison: at d = 0 all 80 bits differ.
  const cv::Size size(60, 44);
  cv::Mat1b l(size), r(size);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) {
      l(y, x) = static_cast<uchar>((x + 9 * y) % 256);
      r(y, x) = static_cast<uchar>(255 - l(y, x));
    }
  const SadConfig s = makeConfig(CostFunction::kCensus, 31, 4, 9);
  const golden::CensusImage cl = golden::censusTransform(l, 9), cr = golden::censusTransform(r, 9);
  const cv::Mat1i sum = golden::windowSum(golden::hammingDistance(cl, cr, 0), 31);
  const cv::Mat1b valid = golden::validRegion(size, s);
  int max_seen = 0;
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x)
      if (valid(y, x)) {
        ASSERT_EQ(sum(y, x), static_cast<int>(s.maxCost()));
        max_seen = std::max(max_seen, sum(y, x));
      }
  EXPECT_EQ(max_seen, 76880);
  expectSameAsReference(l, r, s, "w31 c9 extreme");
}

// ---- the census valid region ----

TEST(GoldenCensus, ValidRegionShrinksByHalfTheCensusWindow) {
  // 47 x 31, w 5, D 10, c 7: rows [5, 26), columns [9 + 5, 47 - 5) = [14, 42).
  const SadConfig s = makeConfig(CostFunction::kCensus, 5, 10, 7);
  const cv::Mat1b v = golden::validRegion({47, 31}, s);
  for (int y = 0; y < 31; ++y)
    for (int x = 0; x < 47; ++x)
      ASSERT_EQ(v(y, x) != 0, y >= 5 && y < 26 && x >= 14 && x < 42) << x << ", " << y;
  const cv::Mat1b l = randomImage({47, 31}, 3), r = randomImage({47, 31}, 4);
  const golden::MatchResult m = golden::match(l, r, s);
  EXPECT_EQ(cv::countNonZero(m.map.valid != v), 0);
  EXPECT_EQ(m.region_pixels, 21 * 28);
  // The smallest frame the census definition accepts works; one column or row less is a ConfigError.
  EXPECT_NO_THROW(golden::match(randomImage({s.minWidth(), s.minHeight()}, 5),
                                randomImage({s.minWidth(), s.minHeight()}, 6), s));
  EXPECT_THROW(golden::match(randomImage({s.minWidth() - 1, 20}, 5), randomImage({s.minWidth() - 1, 20}, 6), s),
               stereo::ConfigError);
  EXPECT_THROW(golden::match(randomImage({40, s.minHeight() - 1}, 5), randomImage({40, s.minHeight() - 1}, 6), s),
               stereo::ConfigError);
}

// ---- the whole model against the reference ----

using Case = std::tuple<CostFunction, int /*w*/, int /*D*/, int /*c*/, int /*lr*/, int /*median*/, int /*levels*/>;

class GoldenMatchVsReference : public ::testing::TestWithParam<Case> {};

// e.g. census_c5_w5_d12_lroff_med3_levels4; the census window only for census.
std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  const auto [cost, w, D, c, lr, median, levels] = info.param;
  const auto off = [](int v) { return v == SadConfig::kOff ? std::string("off") : std::to_string(v); };
  return std::string(cost == CostFunction::kCensus ? "census_c" + std::to_string(c) : "sad") + "_w" +
         std::to_string(w) + "_d" + std::to_string(D) + "_lr" + off(lr) + "_med" + off(median) + "_levels" +
         std::to_string(levels);
}

TEST_P(GoldenMatchVsReference, EveryPixelAndTheRejectedCountAgree) {
  const auto [cost, w, D, c, lr, median, levels] = GetParam();
  const SadConfig s = makeConfig(cost, w, D, c, lr, median);
  // Odd sizes; a random pair, then a shifted pair with a nearer square pasted in (an occlusion edge).
  const cv::Size size(D + w + c + 19, 27);
  const std::string what = std::string(s.costName()) + " w" + std::to_string(w) + " D" + std::to_string(D) + " c" +
                           std::to_string(c) + " lr" + std::to_string(lr) + " median" + std::to_string(median);
  expectSameAsReference(randomImage(size, 21 + w, levels), randomImage(size, 22 + c, levels), s, what + " random");
  golden_test::Pair p = shiftedPair(size, D / 3, 31 + D);
  const int side = 9, top = 8, x0 = size.width / 2;
  const cv::Mat1b square = randomImage({side, side}, 41, levels);
  square.copyTo(p.left(cv::Rect(x0, top, side, side)));
  square.copyTo(p.right(cv::Rect(x0 - (D - 1), top, side, side)));
  expectSameAsReference(p.left, p.right, s, what + " occlusion");
}

INSTANTIATE_TEST_SUITE_P(
    Census, GoldenMatchVsReference,
    ::testing::Values(Case{CostFunction::kCensus, 3, 8, 3, SadConfig::kOff, SadConfig::kOff, 256},
                      Case{CostFunction::kCensus, 5, 12, 5, SadConfig::kOff, SadConfig::kOff, 4},
                      Case{CostFunction::kCensus, 3, 6, 9, SadConfig::kOff, SadConfig::kOff, 256},
                      Case{CostFunction::kCensus, 5, 10, 5, 0, SadConfig::kOff, 256},
                      Case{CostFunction::kCensus, 3, 9, 3, 1, 3, 3},
                      Case{CostFunction::kCensus, 7, 8, 7, 2, 3, 256},
                      Case{CostFunction::kCensus, 5, 7, 9, 1, SadConfig::kOff, 256},
                      Case{CostFunction::kSad, 5, 12, 5, 0, SadConfig::kOff, 256},
                      Case{CostFunction::kSad, 3, 10, 5, 1, 3, 4},
                      Case{CostFunction::kSad, 5, 8, 5, SadConfig::kOff, 3, 256}),
    caseName);

TEST(GoldenMatch, TexturelessPairGivesTheLargestDisparityAndPassesTheCheck) {
  // Every cost is 0, so every tie goes to D - 1, on the left and on the right: nothing is rejected.
  for (CostFunction cost : {CostFunction::kSad, CostFunction::kCensus}) {
    const SadConfig s = makeConfig(cost, 5, 8, 5, 0, 3);
    const cv::Mat1b flat(20, 31, uchar{120});
    const golden::MatchResult m = golden::match(flat, flat, s);
    EXPECT_EQ(m.lr_rejected, 0);
    EXPECT_GT(m.region_pixels, 0);
    for (int y = 0; y < flat.rows; ++y)
      for (int x = 0; x < flat.cols; ++x)
        if (m.map.valid(y, x)) {
          ASSERT_EQ(m.map.value(y, x), 7);
        }
    expectSameAsReference(flat, flat, s, "textureless");
  }
}

TEST(GoldenMatch, CensusFindsAShiftUnderABrightnessChangeThatSadMisses) {
  // Right = left moved 5 px, then 1.5 x + 20: SAD's costs no longer vanish at the shift, census's do.
  golden_test::Pair p = shiftedPair({64, 30}, 5, 77);
  cv::Mat1b l, r;
  p.left.convertTo(l, CV_8U, 0.5);  // 0 .. 127
  p.right.convertTo(r, CV_8U, 0.75, 20.0);
  const golden::MatchResult census = golden::match(l, r, makeConfig(CostFunction::kCensus, 5, 16, 5));
  long long right = 0, valid = 0;
  for (int y = 0; y < l.rows; ++y)
    for (int x = 0; x < l.cols; ++x)
      if (census.map.valid(y, x)) {
        ++valid;
        right += census.map.value(y, x) == 5;
      }
  ASSERT_GT(valid, 0);
  EXPECT_EQ(right, valid);
  const golden::MatchResult sad = golden::match(l, r, makeConfig(CostFunction::kSad, 5, 16));
  EXPECT_LT(cv::countNonZero((sad.map.value == 5) & sad.map.valid), cv::countNonZero(sad.map.valid));
}

// ---- the left-right check on hand-worked maps ----

// One row, 8 columns: left disparities given, right winner given; the check reads both.
TEST(GoldenLeftRight, HandWorkedRow) {
  stereo::DisparityMap map;
  map.frac_bits = 0;
  map.value = (cv::Mat1s(1, 8) << 0, 0, 0, 2, 3, 1, 3, 2);
  map.valid = (cv::Mat1b(1, 8) << 0, 0, 0, 255, 255, 255, 255, 255);
  golden::RightWinner right({8, 1});
  //                          xr:   0  1  2  3  4  5  6  7
  const short dr[8] = {3, 2, 0, 4, 1, 0, 0, 0};
  const uchar exists[8] = {255, 255, 0, 255, 255, 0, 0, 0};
  for (int x = 0; x < 8; ++x) {
    right.disparity(0, x) = dr[x];
    right.exists(0, x) = exists[x];
  }
  // x 3: dL 2 -> xr 1, dR 2: kept.        x 4: dL 3 -> xr 1, dR 2: |1| kept with N 1, rejected with N 0.
  // x 5: dL 1 -> xr 4, dR 1: kept.        x 6: dL 3 -> xr 3, dR 4: |1| as x 4.
  // x 7: dL 2 -> xr 5: no right disparity: rejected with any N.
  stereo::DisparityMap n1 = map;
  n1.value = map.value.clone();
  n1.valid = map.valid.clone();
  EXPECT_EQ(golden::leftRightCheck(n1, right, 1), 1);
  const cv::Mat1b kept1 = (cv::Mat1b(1, 8) << 0, 0, 0, 255, 255, 255, 255, 0);
  EXPECT_EQ(cv::countNonZero(n1.valid != kept1), 0);
  EXPECT_EQ(n1.value(0, 7), 0);
  EXPECT_EQ(n1.value(0, 6), 3);
  stereo::DisparityMap n0 = map;
  n0.value = map.value.clone();
  n0.valid = map.valid.clone();
  EXPECT_EQ(golden::leftRightCheck(n0, right, 0), 3);
  const cv::Mat1b kept0 = (cv::Mat1b(1, 8) << 0, 0, 0, 255, 0, 255, 0, 0);
  EXPECT_EQ(cv::countNonZero(n0.valid != kept0), 0);
}

TEST(GoldenLeftRight, RightWinnerTakesOnlyValidLeftColumnsAndTiesToTheLargerD) {
  // Cost images of one row, W 6; valid left columns 2 .. 4.
  const cv::Mat1b valid = (cv::Mat1b(1, 6) << 0, 0, 255, 255, 255, 0);
  golden::RightWinner right({6, 1});
  const cv::Mat1i c0 = (cv::Mat1i(1, 6) << 0, 0, 9, 5, 7, 0);
  const cv::Mat1i c1 = (cv::Mat1i(1, 6) << 0, 0, 4, 6, 7, 0);
  const cv::Mat1i c2 = (cv::Mat1i(1, 6) << 0, 0, 4, 5, 8, 0);
  golden::rightWinnerTakeAll(c0, 0, valid, right);
  golden::rightWinnerTakeAll(c1, 1, valid, right);
  golden::rightWinnerTakeAll(c2, 2, valid, right);
  // xr 0: d 2 (x 2, cost 4) only.                      xr 1: d 1 (x 2, 4), d 2 (x 3, 5) -> 1.
  // xr 2: d 0 (9), d 1 (x 3, 6), d 2 (x 4, 8) -> 1.    xr 3: d 0 (5), d 1 (x 4, 7) -> 0.
  // xr 4: d 0 (7) -> 0.                                xr 5: no valid left column -> none.
  const short want_d[6] = {2, 1, 1, 0, 0, 0};
  const int want_cost[6] = {4, 4, 6, 5, 7, INT_MAX};
  for (int x = 0; x < 6; ++x) {
    EXPECT_EQ(right.disparity(0, x), want_d[x]) << x;
    EXPECT_EQ(right.cost(0, x), want_cost[x]) << x;
    EXPECT_EQ(right.exists(0, x) != 0, x < 5) << x;
  }
  // A tie: xr 0 at d 3 with cost 4 (x 3) replaces d 2.
  const cv::Mat1i c3 = (cv::Mat1i(1, 6) << 0, 0, 0, 4, 0, 0);
  const cv::Mat1b only3 = (cv::Mat1b(1, 6) << 0, 0, 0, 255, 0, 0);
  golden::rightWinnerTakeAll(c3, 3, only3, right);
  EXPECT_EQ(right.disparity(0, 0), 3);
}

// ---- the median on hand-worked maps ----

TEST(GoldenMedian, HandWorkedMap) {
  stereo::DisparityMap map;
  map.frac_bits = 0;
  map.value = (cv::Mat1s(4, 5) << 1, 2, 3, 4, 5,  //
               9, 9, 1, 7, 2,                    //
               3, 8, 6, 0, 4,                    //
               5, 5, 5, 5, 5);
  map.valid = cv::Mat1b(4, 5, uchar{255});
  map.valid(0, 4) = 0;  // invalid: (1, 3)'s neighbourhood is not all valid
  const stereo::DisparityMap out = golden::median3x3(map);
  // (1, 1): 1 2 3 9 9 1 3 8 6 -> sorted 1 1 2 3 3 6 8 9 9 -> 3.   (1, 2): 2 3 4 9 1 7 8 6 0 -> 4.
  // (2, 1): 9 9 1 3 8 6 5 5 5 -> 5.  (2, 2): 9 1 7 8 6 0 5 5 5 -> 5.  (2, 3): 1 7 2 6 0 4 5 5 5 -> 5.
  const cv::Mat1s want = (cv::Mat1s(4, 5) << 1, 2, 3, 4, 5,  //
                          9, 3, 4, 7, 2,                    //
                          3, 5, 5, 5, 4,                    //
                          5, 5, 5, 5, 5);
  EXPECT_EQ(cv::countNonZero(out.value != want), 0) << out.value;
  EXPECT_EQ(cv::countNonZero(out.valid != map.valid), 0);
  // The input is read, not the partly filtered output: (1, 2) used the original 9 at (1, 1), not its new 3.
  EXPECT_EQ(map.value(1, 1), 9);
}

TEST(GoldenMedian, InvalidPixelsStayInvalidAndUnchanged) {
  stereo::DisparityMap map;
  map.frac_bits = 0;
  map.value = cv::Mat1s(5, 5, short{4});
  map.value(2, 2) = 11;
  map.valid = cv::Mat1b(5, 5, uchar{255});
  map.valid(2, 2) = 0;
  const stereo::DisparityMap out = golden::median3x3(map);
  EXPECT_EQ(out.valid(2, 2), 0);
  EXPECT_EQ(out.value(2, 2), 11);
  // Every pixel's neighbourhood touches the invalid centre or the border: nothing changes.
  EXPECT_EQ(cv::countNonZero(out.value != map.value), 0);
}

// ---- the hole fill on a hand-worked map ----

// SAD, window 3, D 2: m = 1, x0 = D - 1 + m = 2, so V is rows [1, 4) x columns [2, 6) of a 7 x 5 map; 0 = invalid.
TEST(GoldenHoleFill, HandWorkedMap) {
  SadConfig config = makeConfig(CostFunction::kSad, 3, 2);
  config.hole_fill = true;
  stereo::DisparityMap map;
  map.frac_bits = 0;
  map.value = (cv::Mat1s(5, 7) << 0, 0, 0, 0, 0, 0, 0,  //
               0, 0, 5, 0, 0, 7, 0,                      //
               0, 0, 0, 4, 0, 0, 0,                      //
               0, 0, 3, 1, 8, 0, 0,                      //
               0, 0, 0, 0, 0, 0, 0);
  map.valid = map.value != 0;
  map.valid(0, 3) = 255;  // a valid pixel in the top margin (not one the matcher makes) is not a fill source
  const stereo::DisparityMap in = map;
  const long long filled = golden::holeFill(map, config);
  // Row 1: 5 _ _ 7 | _ -> 5 5 5 7 | 7 (the right margin too). Row 2: its first V pixel has no valid left neighbour
  // in columns >= 2 and stays invalid; 4 fills the rest. Row 3: 8 fills the last V pixel and the margin. Row 4 (the
  // bottom margin) copies row 3 from column 2 on; columns 0 and 1 and row 0 stay as they were.
  const cv::Mat1s want = (cv::Mat1s(5, 7) << 0, 0, 0, 0, 0, 0, 0,  //
                          0, 0, 5, 5, 5, 7, 7,                      //
                          0, 0, 0, 4, 4, 4, 4,                      //
                          0, 0, 3, 1, 8, 8, 8,                      //
                          0, 0, 3, 1, 8, 8, 8);
  cv::Mat1b want_valid = want != 0;
  want_valid(0, 3) = 255;
  EXPECT_EQ(cv::countNonZero(map.value(cv::Rect(0, 1, 7, 4)) != want(cv::Rect(0, 1, 7, 4))), 0) << map.value;
  EXPECT_EQ(cv::countNonZero(map.valid != want_valid), 0) << map.valid;
  EXPECT_EQ(filled, 3 + 3 + 2 + 5);
  // Row 0 is untouched (its one valid pixel keeps its value).
  EXPECT_EQ(cv::countNonZero(map.value.row(0) != in.value.row(0)), 0);
}

// With census the margin grows by c / 2: W 9, H 7, window 3, c 3, D 2 -> m = 2, x0 = 3; two bottom rows copy.
TEST(GoldenHoleFill, CensusMarginAndTwoBottomRows) {
  SadConfig config = makeConfig(CostFunction::kCensus, 3, 2, 3);
  config.hole_fill = true;
  stereo::DisparityMap map;
  map.frac_bits = 0;
  map.value = cv::Mat1s(7, 9, short{0});
  map.valid = cv::Mat1b(7, 9, uchar{0});
  for (int y = 2; y < 5; ++y)
    for (int x = 3; x < 7; ++x) {
      map.value(y, x) = static_cast<short>(10 * y + x);
      map.valid(y, x) = 255;
    }
  map.valid(3, 3) = 0;  // the row's first V pixel: nothing to its left in columns >= 3
  map.value(3, 3) = 0;
  golden::holeFill(map, config);
  EXPECT_EQ(map.valid(3, 3), 0);
  for (int y = 2; y < 5; ++y)
    for (int x = 7; x < 9; ++x) EXPECT_EQ(map.value(y, x), 10 * y + 6) << y << "," << x;
  for (int y = 5; y < 7; ++y)
    for (int x = 0; x < 9; ++x) {
      EXPECT_EQ(map.valid(y, x), x >= 3 ? 255 : 0) << y << "," << x;
      if (x >= 3) {
        EXPECT_EQ(map.value(y, x), map.value(4, x)) << y << "," << x;
      }
    }
  for (int x = 0; x < 9; ++x) EXPECT_EQ(map.valid(1, x), 0);
}

// golden::match runs the fill last: the map equals the unfilled one passed through holeFill, which leaves no
// invalid pixel in V or in the margins it covers when nothing is rejected.
TEST(GoldenHoleFill, MatchFillsLastAfterTheCheckAndTheMedian) {
  const auto [left, right] = shiftedPair(cv::Size(48, 20), 3, 7);
  SadConfig off = makeConfig(CostFunction::kCensus, 3, 8, 5, 1, SadConfig::kMedianSize);
  SadConfig on = off;
  on.hole_fill = true;
  stereo::DisparityMap want = golden::match(left, right, off).map;
  const golden::MatchResult got = golden::match(left, right, on);
  const long long filled = golden::holeFill(want, on);
  EXPECT_GT(filled, 0);
  EXPECT_EQ(cv::countNonZero(got.map.value != want.value), 0);
  EXPECT_EQ(cv::countNonZero(got.map.valid != want.valid), 0);
  // The right margin: invalid before the fill, valid after it in every row of V that has a valid pixel (all here).
  const int m = on.margin();
  const cv::Rect margin(48 - m, m, m, 20 - 2 * m);
  const stereo::DisparityMap unfilled = golden::match(left, right, off).map;
  EXPECT_EQ(cv::countNonZero(unfilled.valid(margin)), 0);
  EXPECT_EQ(cv::countNonZero(got.map.valid(margin)), margin.area());
}

TEST(GoldenMatch, RejectedFractionIsOverTheValidRegion) {
  golden::MatchResult r;
  EXPECT_EQ(r.lrRejectedFraction(), 0.0);
  r.region_pixels = 200;
  r.lr_rejected = 50;
  EXPECT_DOUBLE_EQ(r.lrRejectedFraction(), 0.25);
}

}  // namespace
