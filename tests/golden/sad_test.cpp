// Unit tests of the golden SAD model: each stage alone, the whole model against a brute-force reference written
// here from the definition, exact answers on pairs with a known shift, the valid region, the tie rule and the
// input checks.
#include <climits>
#include <cstdlib>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include "golden/sad.hpp"
#include "stereo/config.hpp"
#include "stereo/errors.hpp"
#include "test_images.hpp"

namespace {

using golden_test::periodicPair;
using golden_test::randomImage;
using golden_test::shiftedPair;

// The definition, read literally: for every pixel whose full window and every candidate fit, the w x w SAD of
// each disparity, the lowest kept, a later disparity winning an equal cost. Shares nothing with golden/src.
stereo::DisparityMap bruteForceSad(const cv::Mat1b& left, const cv::Mat1b& right, int window, int disparities) {
  const int r = window / 2;
  stereo::DisparityMap out;
  out.value = cv::Mat1s(left.size(), 0);
  out.valid = cv::Mat1b(left.size(), 0);
  for (int y = r; y < left.rows - r; ++y) {
    for (int x = disparities - 1 + r; x < left.cols - r; ++x) {
      long best_cost = -1;
      int best_d = -1;
      for (int d = 0; d < disparities; ++d) {
        long sad = 0;
        for (int j = -r; j <= r; ++j)
          for (int i = -r; i <= r; ++i) sad += std::abs(int{left(y + j, x + i)} - int{right(y + j, x + i - d)});
        if (best_cost < 0 || sad <= best_cost) {
          best_cost = sad;
          best_d = d;
        }
      }
      out.value(y, x) = static_cast<short>(best_d);
      out.valid(y, x) = 255;
    }
  }
  return out;
}

long long countDifferent(const cv::Mat& a, const cv::Mat& b) { return cv::countNonZero(a != b); }

// ---- stages ----

TEST(GoldenStages, AbsoluteDifferenceIsZeroLeftOfTheDisparity) {
  const cv::Mat1b left = randomImage({23, 5}, 1), right = randomImage({23, 5}, 2);
  const int d = 7;
  const cv::Mat1w ad = golden::absoluteDifference(left, right, d);
  for (int y = 0; y < left.rows; ++y)
    for (int x = 0; x < left.cols; ++x) {
      const int expected = x < d ? 0 : std::abs(int{left(y, x)} - int{right(y, x - d)});
      ASSERT_EQ(ad(y, x), expected) << "x=" << x << " y=" << y;
    }
}

TEST(GoldenStages, WindowSumEqualsDirectSumAndZeroOutside) {
  cv::Mat1w cost(17, 29);
  cv::RNG rng(3);
  for (int y = 0; y < cost.rows; ++y)
    for (int x = 0; x < cost.cols; ++x) cost(y, x) = static_cast<ushort>(rng.uniform(0, 256));
  for (int window : {1, 3, 5, 17}) {
    const int r = window / 2;
    const cv::Mat1i sum = golden::windowSum(cost, window);
    for (int y = 0; y < cost.rows; ++y)
      for (int x = 0; x < cost.cols; ++x) {
        int expected = 0;
        if (y >= r && y < cost.rows - r && x >= r && x < cost.cols - r)
          for (int j = -r; j <= r; ++j)
            for (int i = -r; i <= r; ++i) expected += cost(y + j, x + i);
        ASSERT_EQ(sum(y, x), expected) << "window=" << window << " x=" << x << " y=" << y;
      }
  }
}

TEST(GoldenStages, WinnerTakeAllKeepsLowestAndGivesTiesToLargerDisparity) {
  golden::Winner winner(cv::Size(3, 1));
  EXPECT_EQ(winner.cost(0, 0), INT_MAX);
  // pixel 0: strict minimum at d = 1; pixel 1: tie between d = 0 and d = 2; pixel 2: all equal.
  golden::winnerTakeAll((cv::Mat1i(1, 3) << 5, 4, 7), 0, winner);
  golden::winnerTakeAll((cv::Mat1i(1, 3) << 2, 6, 7), 1, winner);
  golden::winnerTakeAll((cv::Mat1i(1, 3) << 9, 4, 7), 2, winner);
  EXPECT_EQ(winner.disparity(0, 0), 1);
  EXPECT_EQ(winner.cost(0, 0), 2);
  EXPECT_EQ(winner.disparity(0, 1), 2);
  EXPECT_EQ(winner.cost(0, 1), 4);
  EXPECT_EQ(winner.disparity(0, 2), 2);
}

// ---- whole model against the brute-force reference ----

struct Case {
  int width, height, window, disparities, levels;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.width << "x" << c.height << " w" << c.window << " d" << c.disparities << " levels " << c.levels;
}

class GoldenVsBruteForce : public ::testing::TestWithParam<Case> {};

TEST_P(GoldenVsBruteForce, EveryPixelValueAndValidityAgree) {
  const Case c = GetParam();
  const cv::Size size(c.width, c.height);
  const std::uint64_t seed = 1000u + static_cast<std::uint64_t>(c.width * 7 + c.window * 31 + c.disparities);
  const cv::Mat1b left = randomImage(size, seed, c.levels), right = randomImage(size, seed + 1, c.levels);

  const stereo::DisparityMap got = golden::computeSad(left, right, {c.window, c.disparities});
  const stereo::DisparityMap want = bruteForceSad(left, right, c.window, c.disparities);

  EXPECT_EQ(got.frac_bits, 0);
  ASSERT_EQ(got.value.size(), size);
  ASSERT_EQ(got.valid.size(), size);
  EXPECT_EQ(countDifferent(got.valid, want.valid), 0);
  EXPECT_EQ(countDifferent(got.value, want.value), 0);
  EXPECT_GT(cv::countNonZero(want.valid), 0);  // the case compared something
}

// levels 4: many equal SADs, so the tie rule is exercised at random as well as by construction below.
INSTANTIATE_TEST_SUITE_P(
    OddSizes, GoldenVsBruteForce,
    ::testing::Values(Case{7, 5, 3, 1, 256}, Case{21, 9, 3, 16, 256}, Case{21, 9, 3, 16, 4}, Case{263, 7, 3, 256, 256},
                      Case{263, 7, 3, 256, 3}, Case{41, 13, 5, 7, 256}, Case{131, 45, 9, 64, 256},
                      Case{131, 45, 9, 64, 4}, Case{33, 31, 31, 1, 256}, Case{61, 37, 31, 23, 256},
                      Case{289, 33, 31, 256, 256}),
    [](const ::testing::TestParamInfo<Case>& info) {
      const Case& c = info.param;
      return "w" + std::to_string(c.window) + "_d" + std::to_string(c.disparities) + "_" + std::to_string(c.width) +
             "x" + std::to_string(c.height) + "_levels" + std::to_string(c.levels);
    });

// ---- known answers ----

TEST(GoldenKnownShift, EveryValidPixelEqualsTheShift) {
  for (const auto& [window, disparities] : {std::tuple{3, 16}, std::tuple{9, 64}, std::tuple{31, 32}}) {
    for (int k : {0, 1, disparities / 2, disparities - 1}) {
      const cv::Size size(disparities + window + 37, 45);
      const auto pair = shiftedPair(size, k, 50u + static_cast<std::uint64_t>(k));
      const stereo::DisparityMap map = golden::computeSad(pair.left, pair.right, {window, disparities});
      const cv::Mat1b wrong = (map.value != k) & map.valid;
      EXPECT_EQ(cv::countNonZero(wrong), 0) << "window=" << window << " disparities=" << disparities << " k=" << k;
      EXPECT_GT(cv::countNonZero(map.valid), 0);
    }
  }
}

TEST(GoldenValidity, ExactRowAndColumnRangesOnOddSizes) {
  struct Layout {
    int width, height, window, disparities;
    int first_row, end_row, first_col, end_col;  // worked out by hand from the definition
  };
  for (const Layout& l : {Layout{77, 41, 5, 16, 2, 39, 17, 75}, Layout{101, 35, 9, 64, 4, 31, 67, 97},
                          Layout{33, 31, 31, 1, 15, 16, 15, 18}, Layout{19, 3, 3, 16, 1, 2, 16, 18}}) {
    const cv::Size size(l.width, l.height);
    const stereo::SadConfig config{l.window, l.disparities};
    const cv::Mat1b region = golden::validRegion(size, config);
    const stereo::DisparityMap map = golden::computeSad(randomImage(size, 7), randomImage(size, 8), config);
    for (int y = 0; y < l.height; ++y)
      for (int x = 0; x < l.width; ++x) {
        const bool inside = y >= l.first_row && y < l.end_row && x >= l.first_col && x < l.end_col;
        ASSERT_EQ(region(y, x), inside ? 255 : 0) << l.width << "x" << l.height << " x=" << x << " y=" << y;
        ASSERT_EQ(map.valid(y, x), region(y, x)) << l.width << "x" << l.height << " x=" << x << " y=" << y;
        if (!inside) {
          ASSERT_EQ(map.value(y, x), 0) << "invalid pixels hold 0: x=" << x << " y=" << y;
        }
      }
  }
}

// ---- tie rule by construction ----

TEST(GoldenTies, ConstantImagesGiveTheLargestDisparity) {
  for (int disparities : {1, 16, 64}) {
    const cv::Size size(disparities + 9 + 10, 15);
    const cv::Mat1b flat(size, 128);
    const stereo::DisparityMap map = golden::computeSad(flat, flat, {9, disparities});
    const cv::Mat1b wrong = (map.value != disparities - 1) & map.valid;
    EXPECT_EQ(cv::countNonZero(wrong), 0) << "disparities=" << disparities;
    EXPECT_GT(cv::countNonZero(map.valid), 0);
  }
}

TEST(GoldenTies, PeriodicTextureGivesTheLargestTiedDisparity) {
  struct Tie {
    int period, k, disparities, expected;
  };
  // Zero cost at every d = k + n * period below D; the largest of them must win.
  for (const Tie& t : {Tie{7, 2, 16, 9}, Tie{5, 0, 16, 15}, Tie{11, 3, 64, 58}, Tie{16, 5, 16, 5}}) {
    const auto pair = periodicPair(cv::Size(t.disparities + 5 + 23, 17), t.period, t.k, 99);
    const stereo::DisparityMap map = golden::computeSad(pair.left, pair.right, {5, t.disparities});
    const cv::Mat1b wrong = (map.value != t.expected) & map.valid;
    EXPECT_EQ(cv::countNonZero(wrong), 0) << "period=" << t.period << " k=" << t.k;
    EXPECT_GT(cv::countNonZero(map.valid), 0);
  }
}

// ---- input checks ----

TEST(GoldenInput, DifferentSizesOrEmptyIsInputError) {
  const cv::Mat1b a = randomImage({40, 12}, 1), b = randomImage({41, 12}, 2), c = randomImage({40, 11}, 3);
  EXPECT_THROW(golden::computeSad(a, b, {3, 16}), stereo::InputError);
  EXPECT_THROW(golden::computeSad(a, c, {3, 16}), stereo::InputError);
  EXPECT_THROW(golden::computeSad(cv::Mat1b(), a, {3, 16}), stereo::InputError);
  EXPECT_THROW(golden::computeSad(a, cv::Mat1b(), {3, 16}), stereo::InputError);
}

TEST(GoldenInput, FrameTooSmallIsConfigErrorAndTheSmallestFrameWorks) {
  const stereo::SadConfig config{5, 16};
  const cv::Size smallest(config.disparities + config.window, config.window);
  EXPECT_NO_THROW(golden::computeSad(randomImage(smallest, 1), randomImage(smallest, 2), config));
  const cv::Size narrow(smallest.width - 1, smallest.height), low(smallest.width, smallest.height - 1);
  EXPECT_THROW(golden::computeSad(randomImage(narrow, 1), randomImage(narrow, 2), config), stereo::ConfigError);
  EXPECT_THROW(golden::computeSad(randomImage(low, 1), randomImage(low, 2), config), stereo::ConfigError);
}

TEST(GoldenInput, WindowOrDisparitiesOutsideTheDefinitionIsConfigError) {
  const cv::Mat1b a = randomImage({300, 40}, 1), b = randomImage({300, 40}, 2);
  for (const stereo::SadConfig& bad : {stereo::SadConfig{4, 16}, stereo::SadConfig{10, 16}, stereo::SadConfig{1, 16},
                                       stereo::SadConfig{33, 16}, stereo::SadConfig{5, 0},
                                       stereo::SadConfig{5, 257}})
    EXPECT_THROW(golden::computeSad(a, b, bad), stereo::ConfigError)
        << "window=" << bad.window << " disparities=" << bad.disparities;
}

}  // namespace
