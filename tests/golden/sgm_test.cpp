// Unit tests of the golden semi-global matching (golden/sgm.hpp and golden::match with aggregation sgm): small
// frames worked by hand from the definition in stereo/sad_config.hpp (window 1 with the SAD cost, so that
// C(p, d) = |L(x, y) - R(x - d, y)| and V = rows [0, H), columns [D - 1, W)), each path alone, all four together,
// the penalty corners, a V one pixel high and one pixel wide, the left-right check and the median on S; then the
// bound 0 <= L_r <= maxCost + P2 and an independent memoised recursion on random frames.
//
// In the comments, a pixel is (x, y), a cost list is [d = 0, 1, ...], and each recursion step reads
//   L_r(p, d) = C(p, d) + min(L_r(q, d), L_r(q, d - 1) + P1, L_r(q, d + 1) + P1, M + P2) - M,  M = min_k L_r(q, k).
#include <algorithm>
#include <climits>
#include <cstdlib>
#include <functional>
#include <initializer_list>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "golden/sad.hpp"
#include "golden/sgm.hpp"
#include "stereo/config.hpp"
#include "stereo/errors.hpp"
#include "test_images.hpp"

namespace {

using golden::sgm::CostVolume;
using stereo::SadConfig;
namespace path = stereo::sgm_path;

using Rows = std::vector<std::vector<int>>;

cv::Mat1b image(const Rows& rows) {
  cv::Mat1b m(static_cast<int>(rows.size()), static_cast<int>(rows[0].size()));
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) m(y, x) = static_cast<uchar>(rows[y][x]);
  return m;
}

// Window 1, SAD cost, SGM over `paths` with P1, P2.
SadConfig sgmConfig(int disparities, unsigned paths, int p1, int p2) {
  SadConfig s;
  s.window = 1;
  s.disparities = disparities;
  s.aggregation = stereo::Aggregation::kSgm;
  s.sgm_paths = paths;
  s.sgm_p1 = p1;
  s.sgm_p2 = p2;
  s.validate();
  return s;
}

std::vector<int> costs(const CostVolume& v, int x, int y) {
  return std::vector<int>(v.at(y, x), v.at(y, x) + v.disparities);
}

// Expected costs of one volume: {x, y, {d = 0, 1, ...}} for every pixel of V.
struct PixelCosts {
  int x, y;
  std::vector<int> costs;
};
void expectVolume(const CostVolume& v, const std::vector<PixelCosts>& expected, const std::string& what) {
  for (const PixelCosts& e : expected)
    EXPECT_EQ(costs(v, e.x, e.y), e.costs) << what << " at (" << e.x << ", " << e.y << ")";
}

// ---- 1 x 7, D = 4: V is columns 3..6 of one row, so only the left path has a predecessor ----
// L = 3 7 8 1 3 8 1, R = 2 9 7 3 3 8 8.
// C(3) = [|1-3|, |1-7|, |1-9|, |1-2|] = [2, 6, 8, 1]
// C(4) = [|3-3|, |3-3|, |3-7|, |3-9|] = [0, 0, 4, 6]
// C(5) = [|8-8|, |8-3|, |8-3|, |8-7|] = [0, 5, 5, 1]
// C(6) = [|1-8|, |1-8|, |1-3|, |1-3|] = [7, 7, 2, 2]
const Rows kRowLeft = {{3, 7, 8, 1, 3, 8, 1}};
const Rows kRowRight = {{2, 9, 7, 3, 3, 8, 8}};
const std::vector<PixelCosts> kRowCost = {
    {3, 0, {2, 6, 8, 1}}, {4, 0, {0, 0, 4, 6}}, {5, 0, {0, 5, 5, 1}}, {6, 0, {7, 7, 2, 2}}};

TEST(GoldenSgm, CostVolumeIsThePixelCostOverV) {
  const SadConfig s = sgmConfig(4, path::kAll, 2, 5);
  const CostVolume c = golden::sgm::costVolume(image(kRowLeft), image(kRowRight), s);
  ASSERT_EQ(c.rows, 1);
  ASSERT_EQ(c.cols, 7);
  ASSERT_EQ(c.disparities, 4);
  expectVolume(c, kRowCost, "C");
  for (int x = 0; x < 3; ++x) EXPECT_EQ(costs(c, x, 0), std::vector<int>(4, 0)) << "outside V at x " << x;
  // The D costs of a pixel are adjacent: (y, x, d).
  EXPECT_EQ(c.at(0, 5) - c.at(0, 4), 4);
  EXPECT_EQ(c.at(0, 4)[1], c(0, 4, 1));
}

TEST(GoldenSgm, LeftPathAloneOnOneRow) {
  // P1 = 2, P2 = 5. x = 3 has no left neighbour in V: L = C = [2, 6, 8, 1].
  // x = 4 from [2, 6, 8, 1], M = 1: 0+min(2, 6+2, 1+5)-1 = 1; 0+min(6, 2+2, 8+2, 1+5)-1 = 3;
  //        4+min(8, 6+2, 1+2, 1+5)-1 = 6; 6+min(1, 8+2, 1+5)-1 = 6                          -> [1, 3, 6, 6]
  // x = 5 from [1, 3, 6, 6], M = 1: 0+min(1, 3+2, 6)-1 = 0; 5+min(3, 1+2, 6+2, 6)-1 = 7;
  //        5+min(6, 3+2, 6+2, 6)-1 = 9; 1+min(6, 6+2, 6)-1 = 6                              -> [0, 7, 9, 6]
  // x = 6 from [0, 7, 9, 6], M = 0: 7+min(0, 7+2, 5)-0 = 7; 7+min(7, 0+2, 9+2, 5) = 9;
  //        2+min(9, 7+2, 6+2, 5) = 7 (the P2 term); 2+min(6, 9+2, 5) = 7 (P2 again)           -> [7, 9, 7, 7]
  const SadConfig s = sgmConfig(4, path::kLeft, 2, 5);
  const CostVolume c = golden::sgm::costVolume(image(kRowLeft), image(kRowRight), s);
  const CostVolume l = golden::sgm::pathCost(c, s, path::kLeft);
  expectVolume(l, {{3, 0, {2, 6, 8, 1}}, {4, 0, {1, 3, 6, 6}}, {5, 0, {0, 7, 9, 6}}, {6, 0, {7, 9, 7, 7}}}, "L_L");
  // With one path S = L_L; the winners (ties to the larger d): 3, 0, 0, 3. The box winners of C: 3, 1, 0, 2.
  const golden::MatchResult m = golden::match(image(kRowLeft), image(kRowRight), s);
  const std::vector<int> winners = {3, 0, 0, 3};
  for (int x = 3; x < 7; ++x) {
    EXPECT_EQ(m.map.valid(0, x), 255) << x;
    EXPECT_EQ(m.map.value(0, x), winners[x - 3]) << x;
  }
  for (int x = 0; x < 3; ++x) EXPECT_EQ(m.map.valid(0, x), 0) << x;
  EXPECT_EQ(m.region_pixels, 4);
}

TEST(GoldenSgm, PenaltyCornersOnOneRow) {
  const cv::Mat1b left = image(kRowLeft), right = image(kRowRight);
  {
    // P1 = 0, P2 = 1: a step of one disparity is free, a larger one costs 1.
    // x = 4 from [2, 6, 8, 1], M = 1: 0+min(2, 6, 1+1)-1 = 1; 0+min(6, 2, 8, 2)-1 = 1; 4+min(8, 6, 1, 2)-1 = 4;
    //        6+min(1, 8, 2)-1 = 6                                          -> [1, 1, 4, 6]
    // x = 5 from [1, 1, 4, 6], M = 1: 0+min(1, 1, 2)-1 = 0; 5+min(1, 1, 4, 2)-1 = 5; 5+min(4, 1, 6, 2)-1 = 5;
    //        1+min(6, 4, 2)-1 = 2 (the P2 term)                             -> [0, 5, 5, 2]
    // x = 6 from [0, 5, 5, 2], M = 0: 7+min(0, 5, 1) = 7; 7+min(5, 0, 5, 1) = 7; 2+min(5, 5, 2, 1) = 3;
    //        2+min(2, 5, 1) = 3                                            -> [7, 7, 3, 3]; winner 3
    const SadConfig s = sgmConfig(4, path::kLeft, 0, 1);
    const CostVolume l = golden::sgm::pathCost(golden::sgm::costVolume(left, right, s), s, path::kLeft);
    expectVolume(l, {{3, 0, {2, 6, 8, 1}}, {4, 0, {1, 1, 4, 6}}, {5, 0, {0, 5, 5, 2}}, {6, 0, {7, 7, 3, 3}}},
                 "P1 0 P2 1");
    EXPECT_EQ(golden::match(left, right, s).map.value(0, 4), 1);  // S(4) = [1, 1, 4, 6]: the tie goes to d = 1
  }
  {
    // P1 = 2, P2 = 1000: as at P2 = 5 up to x = 5 (the P2 term never won there). At x = 6 from [0, 7, 9, 6]:
    //   d = 2: 2+min(9, 7+2, 6+2, 1000) = 10;  d = 3: 2+min(6, 9+2, 1000) = 8      -> [7, 9, 10, 8]; winner 0
    const SadConfig s = sgmConfig(4, path::kLeft, 2, 1000);
    const CostVolume l = golden::sgm::pathCost(golden::sgm::costVolume(left, right, s), s, path::kLeft);
    expectVolume(l, {{4, 0, {1, 3, 6, 6}}, {5, 0, {0, 7, 9, 6}}, {6, 0, {7, 9, 10, 8}}}, "P2 1000");
    EXPECT_EQ(golden::match(left, right, s).map.value(0, 6), 0);
  }
  {
    // The largest P2 the design takes: nothing can afford a jump, and the result is that of P2 = 1000 here.
    const SadConfig s = sgmConfig(4, path::kLeft, 2, SadConfig::kMaxSgmP2);
    const CostVolume l = golden::sgm::pathCost(golden::sgm::costVolume(left, right, s), s, path::kLeft);
    expectVolume(l, {{6, 0, {7, 9, 10, 8}}}, "P2 65535");
  }
}

TEST(GoldenSgm, OnePixelHighVLeavesTheRowPathsAtC) {
  // Every q of TL, T and TR lies in row -1, outside V: L_r = C, and S over all four = L_L + 3 C.
  // S(3) = [2, 6, 8, 1] x 4 = [8, 24, 32, 4]; S(4) = [1, 3, 6, 6] + 3 [0, 0, 4, 6] = [1, 3, 18, 24];
  // S(5) = [0, 7, 9, 6] + 3 [0, 5, 5, 1] = [0, 22, 24, 9]; S(6) = [7, 9, 7, 7] + 3 [7, 7, 2, 2] = [28, 30, 13, 13].
  const SadConfig s = sgmConfig(4, path::kAll, 2, 5);
  const CostVolume c = golden::sgm::costVolume(image(kRowLeft), image(kRowRight), s);
  for (unsigned p : {path::kTopLeft, path::kTop, path::kTopRight})
    expectVolume(golden::sgm::pathCost(c, s, p), kRowCost, "row path " + std::to_string(p));
  expectVolume(golden::sgm::aggregate(c, s),
               {{3, 0, {8, 24, 32, 4}}, {4, 0, {1, 3, 18, 24}}, {5, 0, {0, 22, 24, 9}}, {6, 0, {28, 30, 13, 13}}},
               "S");
  const golden::MatchResult m = golden::match(image(kRowLeft), image(kRowRight), s);
  const std::vector<int> winners = {3, 0, 0, 3};  // S(6): 13 at d = 2 and 3, the tie to 3
  for (int x = 3; x < 7; ++x) EXPECT_EQ(m.map.value(0, x), winners[x - 3]) << x;
}

// ---- 5 x 3, D = 3: V is columns 2..4 of rows 0..2, a 3 x 3 region ----
// L rows: 2 9 1 4 1 / 7 7 7 6 3 / 1 7 0 6 6;  R rows: 9 0 7 4 3 / 9 1 5 0 0 / 0 8 0 6 3.
// C(2,0) = [|1-7|, |1-0|, |1-9|] = [6, 1, 8]   C(3,0) = [|4-4|, |4-7|, |4-0|] = [0, 3, 4]
// C(4,0) = [|1-3|, |1-4|, |1-7|] = [2, 3, 6]   C(2,1) = [|7-5|, |7-1|, |7-9|] = [2, 6, 2]
// C(3,1) = [|6-0|, |6-5|, |6-1|] = [6, 1, 5]   C(4,1) = [|3-0|, |3-0|, |3-5|] = [3, 3, 2]
// C(2,2) = [|0-0|, |0-8|, |0-0|] = [0, 8, 0]   C(3,2) = [|6-6|, |6-0|, |6-8|] = [0, 6, 2]
// C(4,2) = [|6-3|, |6-6|, |6-0|] = [3, 0, 6]
// P1 = 2, P2 = 5 throughout.
const Rows kSquareLeft = {{2, 9, 1, 4, 1}, {7, 7, 7, 6, 3}, {1, 7, 0, 6, 6}};
const Rows kSquareRight = {{9, 0, 7, 4, 3}, {9, 1, 5, 0, 0}, {0, 8, 0, 6, 3}};
const std::vector<PixelCosts> kSquareCost = {
    {2, 0, {6, 1, 8}}, {3, 0, {0, 3, 4}}, {4, 0, {2, 3, 6}}, {2, 1, {2, 6, 2}}, {3, 1, {6, 1, 5}},
    {4, 1, {3, 3, 2}}, {2, 2, {0, 8, 0}}, {3, 2, {0, 6, 2}}, {4, 2, {3, 0, 6}}};

// L: column 2 is C.
//   (3,0) from [6, 1, 8]: 0+min(6, 1+2, 1+5)-1 = 2; 3+min(1, ..)-1 = 3; 4+min(8, 1+2, 6)-1 = 6     [2, 3, 6]
//   (4,0) from [2, 3, 6]: 2+min(2, 5, 7)-2 = 2; 3+min(3, 2+2, 8, 7)-2 = 4; 6+min(6, 3+2, 7)-2 = 9   [2, 4, 9]
//   (3,1) from [2, 6, 2]: 6+min(2, 8, 7)-2 = 6; 1+min(6, 2+2, 2+2, 7)-2 = 3; 5+min(2, 8, 7)-2 = 5   [6, 3, 5]
//   (4,1) from [6, 3, 5]: 3+min(6, 3+2, 8)-3 = 5; 3+min(3, ..)-3 = 3; 2+min(5, 3+2, 8)-3 = 4       [5, 3, 4]
//   (3,2) from [0, 8, 0]: 0+min(0, ..)-0 = 0; 6+min(8, 0+2, 0+2, 5) = 8; 2+min(0, ..) = 2           [0, 8, 2]
//   (4,2) from [0, 8, 2]: 3+min(0, ..) = 3; 0+min(8, 0+2, 2+2, 5) = 2; 6+min(2, 8+2, 5) = 8         [3, 2, 8]
const std::vector<PixelCosts> kSquareLeftPath = {
    {2, 0, {6, 1, 8}}, {3, 0, {2, 3, 6}}, {4, 0, {2, 4, 9}}, {2, 1, {2, 6, 2}}, {3, 1, {6, 3, 5}},
    {4, 1, {5, 3, 4}}, {2, 2, {0, 8, 0}}, {3, 2, {0, 8, 2}}, {4, 2, {3, 2, 8}}};
// TL: row 0 and column 2 are C.
//   (3,1) from (2,0) [6, 1, 8]: 6+min(6, 1+2, 6)-1 = 8; 1+min(1, ..)-1 = 1; 5+min(8, 1+2, 6)-1 = 7  [8, 1, 7]
//   (4,1) from (3,0) [0, 3, 4]: 3+min(0, ..) = 3; 3+min(3, 0+2, 6, 5) = 5; 2+min(4, 3+2, 5) = 6     [3, 5, 6]
//   (3,2) from (2,1) [2, 6, 2]: 0+min(2, ..)-2 = 0; 6+min(6, 4, 4, 7)-2 = 8; 2+min(2, ..)-2 = 2     [0, 8, 2]
//   (4,2) from (3,1) [8, 1, 7]: 3+min(8, 1+2, 6)-1 = 5; 0+min(1, ..)-1 = 0; 6+min(7, 1+2, 6)-1 = 8  [5, 0, 8]
const std::vector<PixelCosts> kSquareTopLeftPath = {
    {2, 0, {6, 1, 8}}, {3, 0, {0, 3, 4}}, {4, 0, {2, 3, 6}}, {2, 1, {2, 6, 2}}, {3, 1, {8, 1, 7}},
    {4, 1, {3, 5, 6}}, {2, 2, {0, 8, 0}}, {3, 2, {0, 8, 2}}, {4, 2, {5, 0, 8}}};
// T: row 0 is C.
//   (2,1) from [6, 1, 8]: 2+min(6, 3, 6)-1 = 4; 6+min(1, ..)-1 = 6; 2+min(8, 3, 6)-1 = 4            [4, 6, 4]
//   (3,1) from [0, 3, 4]: 6+min(0, ..) = 6; 1+min(3, 0+2, 6, 5) = 3; 5+min(4, 3+2, 5) = 9           [6, 3, 9]
//   (4,1) from [2, 3, 6]: 3+min(2, ..)-2 = 3; 3+min(3, 2+2, 6+2, 7)-2 = 4; 2+min(6, 3+2, 7)-2 = 5  [3, 4, 5]
//   (2,2) from [4, 6, 4]: 0+min(4, ..)-4 = 0; 8+min(6, 4+2, 4+2, 4+5)-4 = 10; 0+min(4, ..)-4 = 0   [0, 10, 0]
//   (3,2) from [6, 3, 9]: 0+min(6, 3+2, 8)-3 = 2; 6+min(3, ..)-3 = 6; 2+min(9, 3+2, 8)-3 = 4         [2, 6, 4]
//   (4,2) from [3, 4, 5]: 3+min(3, ..)-3 = 3; 0+min(4, 3+2, 5+2, 8)-3 = 1; 6+min(5, 4+2, 8)-3 = 8   [3, 1, 8]
const std::vector<PixelCosts> kSquareTopPath = {
    {2, 0, {6, 1, 8}}, {3, 0, {0, 3, 4}}, {4, 0, {2, 3, 6}}, {2, 1, {4, 6, 4}}, {3, 1, {6, 3, 9}},
    {4, 1, {3, 4, 5}}, {2, 2, {0, 10, 0}}, {3, 2, {2, 6, 4}}, {4, 2, {3, 1, 8}}};
// TR: row 0 and column 4 are C.
//   (2,1) from (3,0) [0, 3, 4]: 2+min(0, ..) = 2; 6+min(3, 0+2, 6, 5) = 8; 2+min(4, 3+2, 5) = 6     [2, 8, 6]
//   (3,1) from (4,0) [2, 3, 6]: 6+min(2, ..)-2 = 6; 1+min(3, 4, 8, 7)-2 = 2; 5+min(6, 5, 7)-2 = 8    [6, 2, 8]
//   (2,2) from (3,1) [6, 2, 8]: 0+min(6, 2+2, 7)-2 = 2; 8+min(2, ..)-2 = 8; 0+min(8, 2+2, 7)-2 = 2   [2, 8, 2]
//   (3,2) from (4,1) [3, 3, 2]: 0+min(3, 5, 7)-2 = 1; 6+min(3, 5, 2+2, 7)-2 = 7; 2+min(2, ..)-2 = 2  [1, 7, 2]
const std::vector<PixelCosts> kSquareTopRightPath = {
    {2, 0, {6, 1, 8}}, {3, 0, {0, 3, 4}}, {4, 0, {2, 3, 6}}, {2, 1, {2, 8, 6}}, {3, 1, {6, 2, 8}},
    {4, 1, {3, 3, 2}}, {2, 2, {2, 8, 2}}, {3, 2, {1, 7, 2}}, {4, 2, {3, 0, 6}}};
// S = L + TL + T + TR, and its winner (ties to the larger d); the box winner of C differs at (2,1), (4,1):
//   (2,0) [24, 4, 32] -> 1   (3,0) [2, 12, 18] -> 0   (4,0) [8, 13, 27] -> 0
//   (2,1) [10, 26, 14] -> 0  (3,1) [26, 9, 29] -> 1   (4,1) [14, 15, 17] -> 0   (box: [3, 3, 2] -> 2)
//   (2,2) [2, 34, 2] -> 2    (3,2) [3, 29, 10] -> 0   (4,2) [14, 3, 30] -> 1    (box at (2,1): [2, 6, 2] -> 2)
const std::vector<PixelCosts> kSquareSum = {
    {2, 0, {24, 4, 32}}, {3, 0, {2, 12, 18}},  {4, 0, {8, 13, 27}}, {2, 1, {10, 26, 14}}, {3, 1, {26, 9, 29}},
    {4, 1, {14, 15, 17}}, {2, 2, {2, 34, 2}}, {3, 2, {3, 29, 10}}, {4, 2, {14, 3, 30}}};
const int kSquareWinner[3][3] = {{1, 0, 0}, {0, 1, 0}, {2, 0, 1}};

TEST(GoldenSgm, EachPathAloneOnASquareV) {
  const SadConfig s = sgmConfig(3, path::kAll, 2, 5);
  const CostVolume c = golden::sgm::costVolume(image(kSquareLeft), image(kSquareRight), s);
  expectVolume(c, kSquareCost, "C");
  expectVolume(golden::sgm::pathCost(c, s, path::kLeft), kSquareLeftPath, "L");
  expectVolume(golden::sgm::pathCost(c, s, path::kTopLeft), kSquareTopLeftPath, "TL");
  expectVolume(golden::sgm::pathCost(c, s, path::kTop), kSquareTopPath, "T");
  expectVolume(golden::sgm::pathCost(c, s, path::kTopRight), kSquareTopRightPath, "TR");
  // One path enabled: S is that path's L_r.
  for (unsigned p : path::kOrder) {
    SadConfig one = s;
    one.sgm_paths = p;
    const CostVolume alone = golden::sgm::aggregate(c, one);
    const CostVolume l = golden::sgm::pathCost(c, s, p);
    EXPECT_EQ(alone.data, l.data) << "path " << p;
  }
}

TEST(GoldenSgm, AllFourPathsOnASquareV) {
  const SadConfig s = sgmConfig(3, path::kAll, 2, 5);
  const cv::Mat1b left = image(kSquareLeft), right = image(kSquareRight);
  expectVolume(golden::sgm::aggregate(golden::sgm::costVolume(left, right, s), s), kSquareSum, "S");
  const golden::MatchResult m = golden::match(left, right, s);
  EXPECT_EQ(m.region_pixels, 9);
  EXPECT_EQ(m.lr_rejected, 0);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      EXPECT_EQ(m.map.valid(y, x), x >= 2 ? 255 : 0) << x << "," << y;
      EXPECT_EQ(m.map.value(y, x), x >= 2 ? kSquareWinner[y][x - 2] : 0) << x << "," << y;
    }
}

TEST(GoldenSgm, LeftRightCheckAndMedianReadS) {
  const cv::Mat1b left = image(kSquareLeft), right = image(kSquareRight);
  // Right winner over S at left column xr + d, only left columns in V (2..4), ties to the larger d:
  //   row 0: xr 1: S(2,0,1) = 4, S(3,0,2) = 18 -> 1;  xr 3: S(3,0,0) = 2, S(4,0,1) = 13 -> 0;  xr 4: S(4,0,0) -> 0
  //   row 1: xr 2: S(2,1,0) = 10, S(3,1,1) = 9, S(4,1,2) = 17 -> 1;  xr 4: S(4,1,0) = 14 -> 0
  //   row 2: xr 0: S(2,2,2) = 2 -> 2;  xr 3: S(3,2,0) = 3, S(4,2,1) = 3 -> 1 (the tie)
  // Left pixels against them (x - dL):
  //   (2,0) 1 -> xr 1: 1 ok   (3,0) 0 -> xr 3: 0 ok   (4,0) 0 -> xr 4: 0 ok
  //   (2,1) 0 -> xr 2: 1 off  (3,1) 1 -> xr 2: 1 ok   (4,1) 0 -> xr 4: 0 ok
  //   (2,2) 2 -> xr 0: 2 ok   (3,2) 0 -> xr 3: 1 off  (4,2) 1 -> xr 3: 1 ok
  // N = 0 rejects (2,1) and (3,2); N = 1 keeps all nine.
  SadConfig s = sgmConfig(3, path::kAll, 2, 5);
  s.lr_check = 0;
  golden::MatchResult m = golden::match(left, right, s);
  EXPECT_EQ(m.lr_rejected, 2);
  for (int y = 0; y < 3; ++y)
    for (int x = 2; x < 5; ++x) {
      const bool rejected = (x == 2 && y == 1) || (x == 3 && y == 2);
      EXPECT_EQ(m.map.valid(y, x), rejected ? 0 : 255) << x << "," << y;
      EXPECT_EQ(m.map.value(y, x), rejected ? 0 : kSquareWinner[y][x - 2]) << x << "," << y;
    }
  s.lr_check = 1;
  EXPECT_EQ(golden::match(left, right, s).lr_rejected, 0);

  // Median without the check: only (3,1) has a 3 x 3 neighbourhood inside V; its nine winners 1 0 0 / 0 1 0 /
  // 2 0 1 sort to 0 0 0 0 0 1 1 1 2, median 0 (the winner was 1). Everything else passes unchanged.
  s.lr_check = SadConfig::kOff;
  s.median = SadConfig::kMedianSize;
  m = golden::match(left, right, s);
  for (int y = 0; y < 3; ++y)
    for (int x = 2; x < 5; ++x)
      EXPECT_EQ(m.map.value(y, x), x == 3 && y == 1 ? 0 : kSquareWinner[y][x - 2]) << x << "," << y;
  // With the check at N = 0 first, (2,1) and (3,2) are invalid, so the median leaves (3,1) at 1.
  s.lr_check = 0;
  EXPECT_EQ(golden::match(left, right, s).map.value(1, 3), 1);
}

TEST(GoldenSgm, OnePixelWideVKeepsOnlyTheTopPath) {
  // The three left columns of the square: W = D = 3, so V is column 2 alone. L, TL and TR have q outside V
  // (L_r = C); T is as on the square: [6, 1, 8], [4, 6, 4], [0, 10, 0].
  // S = T + 3 C: (2,0) 4 [6, 1, 8] = [24, 4, 32]; (2,1) [4, 6, 4] + 3 [2, 6, 2] = [10, 24, 10];
  //              (2,2) [0, 10, 0] + 3 [0, 8, 0] = [0, 34, 0].
  Rows left = kSquareLeft, right = kSquareRight;
  for (auto& row : left) row.resize(3);
  for (auto& row : right) row.resize(3);
  const SadConfig s = sgmConfig(3, path::kAll, 2, 5);
  const CostVolume c = golden::sgm::costVolume(image(left), image(right), s);
  const std::vector<PixelCosts> column_cost = {{2, 0, {6, 1, 8}}, {2, 1, {2, 6, 2}}, {2, 2, {0, 8, 0}}};
  for (unsigned p : {path::kLeft, path::kTopLeft, path::kTopRight})
    expectVolume(golden::sgm::pathCost(c, s, p), column_cost, "column path " + std::to_string(p));
  expectVolume(golden::sgm::pathCost(c, s, path::kTop), {{2, 0, {6, 1, 8}}, {2, 1, {4, 6, 4}}, {2, 2, {0, 10, 0}}},
               "T");
  expectVolume(golden::sgm::aggregate(c, s), {{2, 0, {24, 4, 32}}, {2, 1, {10, 24, 10}}, {2, 2, {0, 34, 0}}}, "S");
  // The whole model takes no such frame: validateFrame asks for width >= D + window = 4, a V at least two
  // columns wide, so the stages above are the only place a one-column V occurs.
  EXPECT_THROW(golden::match(image(left), image(right), s), stereo::ConfigError);
}

TEST(GoldenSgm, OneDisparityHasNoNeighbourTerms) {
  // D = 1: L_r(p, 0) = C(p, 0) + min(L_r(q, 0), M + P2) - M = C(p, 0), since M = L_r(q, 0). Every path is C.
  const golden_test::Pair pair = golden_test::shiftedPair(cv::Size(9, 5), 0, 3);
  const SadConfig s = sgmConfig(1, path::kAll, 3, 9);
  const CostVolume c = golden::sgm::costVolume(pair.left, pair.right, s);
  for (unsigned p : path::kOrder) EXPECT_EQ(golden::sgm::pathCost(c, s, p).data, c.data) << p;
}

// ---- random frames: the bound, and an independent recursion ----

// The definition read literally, written differently from golden/src/sgm.cpp: the window cost summed pixel by
// pixel, and L_r as a memoised recursion on (x, y) that calls itself for q.
class Reference {
 public:
  Reference(const cv::Mat1b& l, const cv::Mat1b& r, const SadConfig& s) : l_(l), r_(r), s_(s) {}

  bool inV(int x, int y) const {
    const int m = s_.margin();
    return y >= m && y < l_.rows - m && x >= s_.disparities - 1 + m && x < l_.cols - m;
  }

  long cost(int x, int y, int d) const {
    const int rad = s_.window / 2;
    long sum = 0;
    for (int j = -rad; j <= rad; ++j)
      for (int i = -rad; i <= rad; ++i) sum += pixelCost(x + i, y + j, d);
    return sum;
  }

  const std::vector<long>& path(int bit, int x, int y) {
    auto key = std::make_tuple(bit, x, y);
    auto found = memo_.find(key);
    if (found != memo_.end()) return found->second;
    const int D = s_.disparities;
    std::vector<long> out(static_cast<size_t>(D));
    const int qx = x + path::kDx[bit], qy = y + path::kDy[bit];
    if (!inV(qx, qy)) {
      for (int d = 0; d < D; ++d) out[d] = cost(x, y, d);
    } else {
      const std::vector<long> prev = path(bit, qx, qy);  // a copy: the map may rehash below
      const long m = *std::min_element(prev.begin(), prev.end());
      for (int d = 0; d < D; ++d) {
        long best = std::min(prev[d], m + s_.sgm_p2);
        if (d > 0) best = std::min(best, prev[d - 1] + s_.sgm_p1);
        if (d < D - 1) best = std::min(best, prev[d + 1] + s_.sgm_p1);
        out[d] = cost(x, y, d) + best - m;
      }
    }
    return memo_.emplace(key, out).first->second;
  }

  long sum(int x, int y, int d) {
    long total = 0;
    for (int bit = 0; bit < path::kCount; ++bit)
      if ((s_.sgm_paths & path::kOrder[bit]) != 0u) total += path(bit, x, y)[d];
    return total;
  }

 private:
  int census(const cv::Mat1b& img, int x, int y, int k) const {
    const int c = s_.census_window / 2;
    const int dy = k / s_.census_window - c, dx = k % s_.census_window - c;
    return img(y + dy, x + dx) < img(y, x) ? 1 : 0;
  }
  long pixelCost(int x, int y, int d) const {
    if (!s_.census()) return std::abs(int{l_(y, x)} - int{r_(y, x - d)});
    long differ = 0;
    const int centre = s_.census_window * s_.census_window / 2;
    for (int k = 0; k < s_.census_window * s_.census_window; ++k)
      if (k != centre) differ += census(l_, x, y, k) != census(r_, x - d, y, k);
    return differ;
  }

  const cv::Mat1b& l_;
  const cv::Mat1b& r_;
  SadConfig s_;
  std::map<std::tuple<int, int, int>, std::vector<long>> memo_;
};

struct Case {
  stereo::CostFunction cost;
  int window, disparities;
  unsigned paths;
  int p1, p2;
  int width, height;
  int lr_check, median;
};

TEST(GoldenSgm, MatchesAMemoisedRecursionOnRandomFrames) {
  using stereo::CostFunction;
  const int off = SadConfig::kOff;
  const std::vector<Case> cases = {
      {CostFunction::kSad, 1, 4, path::kAll, 8, 40, 14, 7, off, off},
      {CostFunction::kSad, 3, 5, path::kAll, 30, 300, 16, 8, 1, off},
      {CostFunction::kSad, 1, 2, path::kLeft | path::kTop, 0, 1, 9, 6, off, 3},
      {CostFunction::kCensus, 1, 6, path::kAll, 3, 20, 17, 9, 0, 3},
      {CostFunction::kCensus, 3, 4, path::kTopLeft | path::kTopRight, 5, 6, 15, 10, 2, off},
      {CostFunction::kCensus, 1, 3, path::kTop, 1, 65535, 8, 7, off, off},
      {CostFunction::kSad, 1, 7, path::kLeft | path::kTopLeft | path::kTop, 2, 9, 12, 5, 0, 3},
  };
  int seed = 40;
  for (const Case& k : cases) {
    SadConfig s = sgmConfig(k.disparities, k.paths, k.p1, k.p2);
    s.cost = k.cost;
    s.census_window = 3;
    s.window = k.window;
    s.lr_check = k.lr_check;
    s.median = k.median;
    s.validate();
    const std::string name = std::string(s.costName()) + " w" + std::to_string(k.window) + " D" +
                             std::to_string(k.disparities) + " paths " + stereo::sgmPathsName(k.paths);
    // Few grey levels: many equal costs, so many ties in the winners.
    const cv::Mat1b left = golden_test::randomImage(cv::Size(k.width, k.height), ++seed, 6);
    const cv::Mat1b right = golden_test::randomImage(cv::Size(k.width, k.height), ++seed, 6);
    Reference ref(left, right, s);
    const CostVolume c = golden::sgm::costVolume(left, right, s);
    const CostVolume sum = golden::sgm::aggregate(c, s);
    std::vector<CostVolume> paths;
    for (unsigned p : path::kOrder) paths.push_back(golden::sgm::pathCost(c, s, p));
    cv::Mat1s expected(left.size(), 0);
    cv::Mat1b valid(left.size(), 0);
    int mismatches = 0;
    for (int y = 0; y < left.rows; ++y)
      for (int x = 0; x < left.cols; ++x) {
        if (!ref.inV(x, y)) {
          for (int d = 0; d < s.disparities; ++d) mismatches += sum(y, x, d) != 0;
          continue;
        }
        valid(y, x) = 255;
        int best = 0;
        for (int d = 0; d < s.disparities; ++d) {
          mismatches += c(y, x, d) != ref.cost(x, y, d);
          for (int bit = 0; bit < path::kCount; ++bit)
            if ((k.paths & path::kOrder[bit]) != 0u)
              mismatches += paths[bit](y, x, d) != ref.path(bit, x, y)[d];
          mismatches += sum(y, x, d) != ref.sum(x, y, d);
          if (ref.sum(x, y, d) <= ref.sum(x, y, best)) best = d;
        }
        expected(y, x) = static_cast<short>(best);
      }
    EXPECT_EQ(mismatches, 0) << name;

    // The left-right check and the median on the reference's S, written out here.
    long long rejected = 0;
    if (s.lrCheck()) {
      const cv::Mat1s winners = expected.clone();
      for (int y = 0; y < left.rows; ++y)
        for (int x = 0; x < left.cols; ++x) {
          if (!valid(y, x)) continue;
          const int xr = x - winners(y, x);
          int dr = -1;
          long best = LONG_MAX;
          for (int d = 0; d < s.disparities; ++d)
            if (ref.inV(xr + d, y) && ref.sum(xr + d, y, d) <= best) {
              best = ref.sum(xr + d, y, d);
              dr = d;
            }
          if (dr < 0 || std::abs(dr - winners(y, x)) > s.lr_check) {
            valid(y, x) = 0;
            expected(y, x) = 0;
            ++rejected;
          }
        }
    }
    if (s.medianFilter()) {
      const cv::Mat1s before = expected.clone();
      for (int y = 1; y + 1 < left.rows; ++y)
        for (int x = 1; x + 1 < left.cols; ++x) {
          std::vector<int> nine;
          for (int j = -1; j <= 1; ++j)
            for (int i = -1; i <= 1; ++i)
              if (valid(y + j, x + i)) nine.push_back(before(y + j, x + i));
          if (nine.size() == 9) {
            std::sort(nine.begin(), nine.end());
            expected(y, x) = static_cast<short>(nine[4]);
          }
        }
    }
    const golden::MatchResult m = golden::match(left, right, s);
    EXPECT_EQ(m.lr_rejected, rejected) << name;
    EXPECT_EQ(cv::countNonZero(m.map.valid != valid), 0) << name;
    EXPECT_EQ(cv::countNonZero(m.map.value != expected), 0) << name;
  }
}

TEST(GoldenSgm, PathCostsStayWithinTheBound) {
  // 0 <= L_r <= maxCost + P2, the bound every SGM register width is derived from. Census c 3, window 3:
  // maxCost = 9 x 8 = 72; P2 = 40. Textured left, and a right view that is noise: costs spread over the range.
  SadConfig s = sgmConfig(8, path::kAll, 6, 40);
  s.cost = stereo::CostFunction::kCensus;
  s.census_window = 3;
  s.window = 3;
  s.validate();
  const cv::Mat1b left = golden_test::randomImage(cv::Size(40, 16), 7);
  const cv::Mat1b right = golden_test::randomImage(cv::Size(40, 16), 8);
  const CostVolume c = golden::sgm::costVolume(left, right, s);
  const auto bound = static_cast<std::int32_t>(s.maxPathCost());
  ASSERT_EQ(bound, 72 + 40);
  std::int32_t overall_max = 0;
  for (unsigned p : path::kOrder) {
    const CostVolume l = golden::sgm::pathCost(c, s, p);
    const auto [low, high] = std::minmax_element(l.data.begin(), l.data.end());
    EXPECT_GE(*low, 0) << p;
    EXPECT_LE(*high, bound) << p;
    overall_max = std::max(overall_max, *high);
  }
  // The recursion does add to C: some L_r exceeds the largest window cost of the frame.
  EXPECT_GT(overall_max, *std::max_element(c.data.begin(), c.data.end()));
  const CostVolume sum = golden::sgm::aggregate(c, s);
  EXPECT_LE(*std::max_element(sum.data.begin(), sum.data.end()), static_cast<std::int32_t>(s.maxAggregatedCost()));
}

TEST(GoldenSgm, BoxMatchingIsUnchangedBySgmParameters) {
  // With aggregation box the SGM fields are not read: the same map whatever they hold.
  const golden_test::Pair pair = golden_test::shiftedPair(cv::Size(30, 12), 3, 11);
  SadConfig box;
  box.window = 3;
  box.disparities = 6;
  SadConfig other = box;
  other.sgm_paths = path::kTop;
  other.sgm_p1 = 1;
  other.sgm_p2 = 2;
  const golden::MatchResult a = golden::match(pair.left, pair.right, box);
  const golden::MatchResult b = golden::match(pair.left, pair.right, other);
  EXPECT_EQ(cv::countNonZero(a.map.value != b.map.value), 0);
  EXPECT_EQ(cv::countNonZero(a.map.valid != b.map.valid), 0);
}

}  // namespace
