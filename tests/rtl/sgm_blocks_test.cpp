// SgmAggregation alone, through its ports: its latency (D / P + 3 for every slot, work or not) and the T path's
// memory (write at column xc, read back by the next row) against values worked out by hand; a neighbour outside V
// gives L = C. The harness (block_harness.hpp) writes script[i] at edge i, the block samples it at edge i + 1.
// One simulation per test process.
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "../support/pipeline_config.hpp"
#include "block_harness.hpp"
#include "sgm_aggregation.hpp"

namespace {

using harness::period;

TEST(SgmBlocks, TopPathTwoRowsTwoGroupsLatencyAndValues) {
  // D = 2, P = 1 (two groups), the T path only, P1 = 1, P2 = 3; a 4 x 2 frame of centres, row 0 outside V's
  // reach (no q), row 1 with q = the pixel above, except at x = 3 (its bit cleared: L = C).
  // Row 0: C(x) = {x, 2} = L. Row 1: C = {1, 1}, L(q) = {x, 2}, M(q) = min(x, 2):
  //   x = 0: min(0, -, 3, 3) = 0, min(2, 1, -, 3) = 1      -> {1, 2}
  //   x = 1: min(1, -, 3, 4) = 1, min(2, 2, -, 4) = 2      -> {1, 2}
  //   x = 2: min(2, -, 3, 5) = 2, min(2, 3, -, 5) = 2      -> {1, 1}
  //   x = 3: q cleared                                      -> {1, 1}
  stereo::PipelineConfig config = testcfg::pipeline(1, 2, 1, 16);
  config.sad.aggregation = stereo::Aggregation::kSgm;
  config.sad.sgm_paths = stereo::sgm_path::kTop;
  config.sad.sgm_p1 = 1;
  config.sad.sgm_p2 = 3;
  config.validate();
  const int top_bit = 2;  // sgm_path::kOrder[2] == kTop
  std::vector<rtl::CostBeat> script;
  std::vector<std::vector<std::uint32_t>> expected;  // per work slot, S of its group
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) {
      const std::vector<std::uint32_t> c = y == 0 ? std::vector<std::uint32_t>{static_cast<std::uint32_t>(x), 2}
                                                  : std::vector<std::uint32_t>{1, 1};
      const std::vector<std::vector<std::uint32_t>> s{{0, 2}, {1, 2}, {2, 2}, {3, 2}, {1, 2}, {1, 2}, {1, 1}, {1, 1}};
      for (int g = 0; g < 2; ++g) {
        rtl::CostBeat b;
        b.slot.work = true;
        b.slot.new_column = g == 0;
        b.slot.column = static_cast<std::uint16_t>(x);
        b.slot.group = static_cast<std::uint16_t>(g);
        b.slot.sgm_centre = static_cast<std::uint16_t>(x);
        b.slot.sgm_region = rtl::kSgmCentreInRegion | (x == 3 ? rtl::kSgmCentreLastColumn : 0u) |
                            (y == 1 && x != 3 ? 1u << top_bit : 0u);
        b.cost = {c[static_cast<std::size_t>(g)]};
        script.push_back(b);
        expected.push_back({s[static_cast<std::size_t>(4 * y + x)][static_cast<std::size_t>(g)]});
      }
      if (x == 1) {  // an idle slot between pixels keeps its place too
        rtl::CostBeat idle;
        idle.cost = {0};
        idle.slot.emit = true;
        idle.slot.column = 99;
        script.push_back(idle);
        expected.emplace_back();
      }
    }
  sc_core::sc_clock clk("clk", period());
  sc_core::sc_signal<bool> reset("reset");
  sc_core::sc_signal<rtl::CostBeat> in("in"), out("out");
  harness::Driver<rtl::CostBeat> drive("drive", script);
  rtl::SgmAggregation sgm("sgm", config);
  harness::Recorder<rtl::CostBeat> rec("rec");
  drive.clk(clk), drive.out(in);
  sgm.clk(clk), sgm.reset(reset), sgm.costs(in), sgm.aggregated(out);
  rec.clk(clk), rec.in(out);
  const int k = rtl::SgmAggregation::latency(config);
  EXPECT_EQ(k, 2 + 3);
  sc_core::sc_start(period() * static_cast<double>(script.size() + k + 4));

  ASSERT_GE(rec.recorded.size(), script.size() + 1 + k);
  for (std::size_t i = 0; i < script.size(); ++i) {
    const rtl::CostBeat& o = rec.recorded[i + 1 + static_cast<std::size_t>(k)];
    EXPECT_EQ(o.slot, script[i].slot) << "slot " << i;
    if (script[i].slot.work) {
      EXPECT_EQ(o.cost, expected[i]) << "slot " << i << " " << script[i].slot;
    }
  }
}

}  // namespace
