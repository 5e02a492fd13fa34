// The SGM path cells and the L path unit (SgmPathUnit) against values worked out by hand, without a simulation
// kernel (the L path has no memory). The row paths' memories run in the block test (sgm_blocks_test.cpp) and the
// whole aggregation against the golden model in the sim tests.
#include <gtest/gtest.h>

#include <vector>

#include "../support/pipeline_config.hpp"
#include "sgm_path_unit.hpp"

namespace {

stereo::PipelineConfig sgmConfig(int disparities, int units, unsigned paths, int p1, int p2) {
  stereo::PipelineConfig c = testcfg::pipeline(1, disparities, units, 64);
  c.sad.aggregation = stereo::Aggregation::kSgm;
  c.sad.sgm_paths = paths;
  c.sad.sgm_p1 = p1;
  c.sad.sgm_p2 = p2;
  c.validate();
  return c;
}

TEST(SgmPathCells, EachTermOfTheMinimumWinsSomewhere) {
  // C = {5, 1, 7, 3}, L(q) = {10, 2, 8, 20}, M(q) = 2, P1 = 3, P2 = 10 (M + P2 = 12):
  //   d0: min(10, -, 2 + 3, 12) = 5       -> 5 + 5 - 2 = 8   (the d + 1 neighbour)
  //   d1: min(2, 13, 11, 12) = 2          -> 1 + 0 = 1       (the same disparity)
  //   d2: min(8, 5, 23, 12) = 5           -> 7 + 3 = 10      (the d - 1 neighbour)
  //   d3: min(20, 11, -, 12) = 11         -> 3 + 9 = 12      (d - 1 again; M + P2 = 12 loses by one)
  const std::vector<std::uint32_t> cost{5, 1, 7, 3};
  const std::vector<std::uint32_t> prev{rtl::kSgmFar, 10, 2, 8, 20, rtl::kSgmFar};
  std::vector<std::uint32_t> out(4);
  // The cells return the new L's minimum, M_r(p), here at d1.
  EXPECT_EQ(rtl::sgmPathCells(cost.data(), prev.data() + 1, 2, 3, 10, 4, out.data()), 1u);
  EXPECT_EQ(out, (std::vector<std::uint32_t>{8, 1, 10, 12}));
  // A jump wins when every neighbour is far: L(q) = {0, 40, 40, 40}, M = 0, P2 = 10 -> 10 at d >= 2.
  const std::vector<std::uint32_t> far{rtl::kSgmFar, 0, 40, 40, 40, rtl::kSgmFar};
  EXPECT_EQ(rtl::sgmPathCells(cost.data(), far.data() + 1, 0, 3, 10, 4, out.data()), 4u);
  EXPECT_EQ(out, (std::vector<std::uint32_t>{5, 1 + 3, 7 + 10, 3 + 10}));
  EXPECT_EQ(rtl::sgmMinimum(prev.data() + 1, 4), 2u);
}

// One row of four pixels through the L unit, D = 3, P1 = 2, P2 = 5, with and without the M register.
void runLeftRow(int units) {
  rtl::SgmPathUnit unit(sgmConfig(3, units, stereo::sgm_path::kLeft, 2, 5), 0);
  ASSERT_FALSE(unit.rowPath());
  const std::vector<std::vector<std::uint32_t>> cost{{4, 0, 6}, {1, 3, 2}, {0, 0, 9}, {7, 8, 9}};
  const std::vector<bool> q_in{false, true, true, false};  // the row's first pixel, then its left neighbours in V
  // Pixel 1: L(q) = {4, 0, 6}, M = 0: {1 + 2, 3 + 0, 2 + 2}; pixel 2: L(q) = {3, 3, 4}, M = 3: {0, 0, 9 + 1};
  // pixel 3: q outside V, L = C.
  const std::vector<std::vector<std::uint32_t>> expected{{4, 0, 6}, {3, 3, 4}, {0, 0, 10}, {7, 8, 9}};
  for (std::size_t i = 0; i < cost.size(); ++i) {
    unit.loadPath(cost[i].data(), q_in[i]);
    unit.storePath(static_cast<int>(i));
    EXPECT_EQ(std::vector<std::uint32_t>(unit.costs(), unit.costs() + 3), expected[i]) << "pixel " << i;
  }
}

TEST(SgmPathUnit, LeftPathOneRowOneCycleLoop) { runLeftRow(3); }
TEST(SgmPathUnit, LeftPathOneRowWithTheMRegister) { runLeftRow(1); }

TEST(SgmPathUnit, RowPathsNeedThreeEdgesFromWriteToRead) {
  // (W - 1) D / P >= 3: W >= 4 at one group, 3 at two, 2 from three groups on; no limit with the L path alone.
  EXPECT_EQ(sgmConfig(1, 1, stereo::sgm_path::kTop, 2, 5).sgmMinWidth(), 4);
  EXPECT_EQ(sgmConfig(2, 1, stereo::sgm_path::kTopLeft, 2, 5).sgmMinWidth(), 3);
  EXPECT_EQ(sgmConfig(3, 1, stereo::sgm_path::kTopRight, 2, 5).sgmMinWidth(), 2);
  EXPECT_EQ(sgmConfig(1, 1, stereo::sgm_path::kLeft, 2, 5).sgmMinWidth(), 0);
  const stereo::PipelineConfig narrow = sgmConfig(1, 1, stereo::sgm_path::kTop, 2, 5);
  EXPECT_THROW(narrow.validateFrame(3, 8), stereo::ConfigError);
  EXPECT_NO_THROW(narrow.validateFrame(4, 8));
  EXPECT_NO_THROW(sgmConfig(1, 1, stereo::sgm_path::kLeft, 2, 5).validateFrame(2, 8));
}

}  // namespace
