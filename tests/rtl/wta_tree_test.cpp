// WtaTree alone: the winner appears exactly ceil(log2 P) + 1 cycles after its costs, ties go to the larger
// disparity inside a group and across groups, and slots without work leave the running winner alone.
#include <gtest/gtest.h>

#include <random>

#include "block_harness.hpp"
#include "wta_tree.hpp"

namespace {

TEST(WtaTree, LatencyTiesAndRunningWinnerAcrossGroups) {
  stereo::PipelineConfig config;
  config.sad.window = 3;
  config.sad.disparities = 24;
  config.parallel_units = 6;  // 4 groups, a tree of 3 levels over 6 leaves (odd tails on the way)
  const int groups = config.sweeps();
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> cost(0, 4);  // a narrow range: ties everywhere

  std::vector<rtl::CostBeat> script;
  std::vector<int> expected;  // winner after each beat that ends a pixel, -1 elsewhere
  for (int pixel = 0; pixel < 40; ++pixel) {
    std::uint32_t best = ~0u;
    int best_d = -1;
    for (int g = 0; g < groups; ++g) {
      rtl::CostBeat b;
      b.slot.work = true;
      b.slot.group = static_cast<std::uint16_t>(g);
      b.cost.resize(6);
      for (int u = 0; u < 6; ++u) {
        b.cost[static_cast<std::size_t>(u)] = static_cast<std::uint32_t>(cost(rng));
        if (b.cost[static_cast<std::size_t>(u)] <= best) {
          best = b.cost[static_cast<std::size_t>(u)];
          best_d = g * 6 + u;
        }
      }
      script.push_back(b);
      expected.push_back(g == groups - 1 ? best_d : -1);
      if (pixel % 5 == 0) {  // an idle slot in the middle of a pixel's groups
        rtl::CostBeat idle;
        idle.cost.assign(6, 0);
        script.push_back(idle);
        expected.push_back(-1);
      }
    }
  }
  sc_core::sc_clock clk("clk", harness::period());
  sc_core::sc_signal<bool> reset("reset");
  sc_core::sc_signal<rtl::CostBeat> costs("costs");
  sc_core::sc_signal<rtl::WinnerBeat> winner("winner");
  rtl::CostBeat idle;
  idle.cost.assign(6, 0);
  costs.write(idle);
  harness::Driver<rtl::CostBeat> driver("driver", script);
  rtl::WtaTree wta("wta", config);
  harness::Recorder<rtl::WinnerBeat> recorder("recorder");
  driver.clk(clk);
  driver.out(costs);
  wta.clk(clk);
  wta.reset(reset);
  wta.costs(costs);
  wta.winner(winner);
  recorder.clk(clk);
  recorder.in(winner);
  sc_core::sc_start(harness::period() * static_cast<double>(script.size() + 10));

  const std::size_t k = static_cast<std::size_t>(rtl::WtaTree::latency(config));
  ASSERT_EQ(k, 4u);
  int checked = 0;
  for (std::size_t i = 0; i < script.size(); ++i) {
    const rtl::WinnerBeat& out = recorder.recorded[i + 1 + k];
    ASSERT_EQ(out.slot, script[i].slot) << "beat " << i;
    if (expected[i] < 0) continue;
    ASSERT_EQ(out.disparity, expected[i]) << "beat " << i;
    ++checked;
  }
  EXPECT_EQ(checked, 40);
}

}  // namespace
