// M4kRam in a simulation: a clocked process plays a script of reads and writes, one step per rising edge, and
// records q() at every edge. The registered read shows as exactly one cycle: the word of a read at edge t is q() at
// edge t + 1 and not at edge t; a write and a read of the same address at one edge return the old word in either
// call order; q() holds until the next read.
#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "block_harness.hpp"
#include "m4k_ram.hpp"

namespace {

class RamPlayer : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  using Step = std::function<void(rtl::M4kRam&)>;
  RamPlayer(sc_core::sc_module_name name, std::vector<Step> script)
      : sc_module(name), ram(8, 2), script_(std::move(script)) {
    SC_HAS_PROCESS(RamPlayer);
    SC_METHOD(tick);
    sensitive << clk.pos();
    dont_initialize();
  }
  rtl::M4kRam ram;
  std::vector<int> q_before, q_after;  // q()[0] before and after the edge's step

 private:
  void tick() {
    q_before.push_back(ram.q()[0]);
    if (edge_ < script_.size() && script_[edge_]) script_[edge_](ram);
    q_after.push_back(ram.q()[0]);
    ++edge_;
  }
  std::vector<Step> script_;
  std::size_t edge_ = 0;
};

TEST(M4kRamTiming, ReadLatencyIsOneCycleAndSameEdgeWriteReturnsOldData) {
  const std::uint8_t a[2] = {11, 12}, b[2] = {21, 22}, c[2] = {31, 32};
  std::vector<RamPlayer::Step> script(10);
  script[0] = [&](rtl::M4kRam& r) { r.write(5, a); };
  script[1] = [&](rtl::M4kRam& r) { r.read(5); };
  script[3] = [&](rtl::M4kRam& r) {  // write before read at one edge
    r.write(5, b);
    r.read(5);
  };
  script[5] = [&](rtl::M4kRam& r) {  // read before write at one edge
    r.read(5);
    r.write(5, c);
  };
  script[7] = [&](rtl::M4kRam& r) { r.read(5); };
  sc_core::sc_clock clk("clk", harness::period());
  RamPlayer player("player", script);
  player.clk(clk);
  sc_core::sc_start(10 * harness::period());
  const std::vector<int>& q = player.q_after;
  ASSERT_GE(q.size(), 9u);
  // Edge 1 reads 5: q changes at edge 2, not at edge 1.
  EXPECT_EQ(q[1], 0);
  EXPECT_EQ(player.q_before[2], 11);
  EXPECT_EQ(q[2], 11);
  // Edge 3 writes b and reads 5: the old word a (at edge 4), held through edge 5's read until edge 6.
  EXPECT_EQ(q[3], 11);
  EXPECT_EQ(q[4], 11);
  EXPECT_EQ(q[5], 11);
  // Edge 5 reads b (written at edge 3), then writes c: b at edge 6.
  EXPECT_EQ(q[6], 21);
  EXPECT_EQ(q[7], 21);
  // Edge 7 reads c.
  EXPECT_EQ(q[8], 31);
  EXPECT_EQ(player.ram.lastReadAddress(), 5);
}

}  // namespace
