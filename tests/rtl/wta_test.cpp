// The winner-take-all comparator, level and tree, without a simulation kernel.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "wta_tree.hpp"

namespace {

// Reference: the largest disparity among the minimum costs.
rtl::Candidate reference(const std::vector<rtl::Candidate>& c) {
  rtl::Candidate best = c[0];
  for (const rtl::Candidate& x : c)
    if (x.cost < best.cost || (x.cost == best.cost && x.disparity > best.disparity)) best = x;
  return best;
}

std::vector<rtl::Candidate> candidates(int n, std::mt19937& rng, int cost_range) {
  std::vector<rtl::Candidate> c(static_cast<std::size_t>(n));
  std::uniform_int_distribution<int> cost(0, cost_range);
  for (int i = 0; i < n; ++i) c[static_cast<std::size_t>(i)] = {static_cast<std::uint32_t>(cost(rng)),
                                                                static_cast<std::uint16_t>(i)};
  return c;
}

TEST(WtaNode, TieGoesToTheHigherDisparity) {
  const rtl::Candidate low{10, 3}, high{10, 7};
  EXPECT_EQ(rtl::wtaNode(low, high).disparity, 7);
  EXPECT_EQ(rtl::wtaNode({9, 3}, {10, 7}).disparity, 3);
  EXPECT_EQ(rtl::wtaNode({11, 3}, {10, 7}).disparity, 7);
}

TEST(WtaLevel, PairsNeighboursAndPassesTheOddTail) {
  const std::vector<rtl::Candidate> in{{5, 0}, {5, 1}, {2, 2}, {3, 3}, {1, 4}};
  std::vector<rtl::Candidate> out(3);
  ASSERT_EQ(rtl::wtaReduceLevel(in.data(), 5, out.data()), 3);
  EXPECT_EQ(out[0].disparity, 1);
  EXPECT_EQ(out[1].disparity, 2);
  EXPECT_EQ(out[2].disparity, 4);
}

TEST(WtaTreeFunction, EqualsReferenceOnRandomCostsWithManyTies) {
  std::mt19937 rng(7);
  for (int n : {1, 2, 3, 5, 16, 48, 64, 100, 256}) {
    for (int trial = 0; trial < 200; ++trial) {
      const auto c = candidates(n, rng, trial % 2 == 0 ? 3 : 1000);  // small ranges force ties
      const rtl::Candidate expect = reference(c);
      const rtl::Candidate tree = rtl::wtaReduce(c.data(), n);
      ASSERT_EQ(tree.disparity, expect.disparity) << "n=" << n;
      ASSERT_EQ(tree.cost, expect.cost);
      // Level by level, as the pipelined tree evaluates it.
      std::vector<rtl::Candidate> level = c, next(c.size());
      int m = n;
      while (m > 1) {
        m = rtl::wtaReduceLevel(level.data(), m, next.data());
        std::swap(level, next);
      }
      ASSERT_EQ(level[0].disparity, expect.disparity) << "n=" << n;
      // The key encoding the pipelined tree stores makes the same choice at every node.
      std::vector<std::uint64_t> keys, next_keys(c.size());
      for (const rtl::Candidate& x : c) keys.push_back(rtl::wtaKey(x.cost, x.disparity));
      m = n;
      while (m > 1) {
        m = rtl::wtaReduceKeys(keys.data(), m, next_keys.data());
        std::swap(keys, next_keys);
      }
      ASSERT_EQ(rtl::wtaCandidate(keys[0]).disparity, expect.disparity) << "n=" << n;
      ASSERT_EQ(rtl::wtaCandidate(keys[0]).cost, expect.cost);
      // The one-step minimum the simulated tree computes at its input, for candidates of disparities 40 ...
      std::vector<std::uint32_t> costs;
      for (const rtl::Candidate& x : c) costs.push_back(x.cost);
      const rtl::Candidate once = rtl::wtaCandidate(rtl::wtaMinKey(costs.data(), n, 40));
      ASSERT_EQ(once.disparity, 40 + expect.disparity) << "n=" << n;
      ASSERT_EQ(once.cost, expect.cost);
    }
  }
}

}  // namespace
