// tb::EdgeClock's direct mode (testbench/edge_clock.hpp): the blocks it ticks itself see the same edges at the
// same cycles, and the same reset values, as blocks with their own process on an sc_clock, provided the testbench
// defers the edge after each reset write between two sc_start calls; a process that waits for a direct clock's
// edge is refused.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include <systemc>

#include "clocked_block.hpp"
#include "edge_clock.hpp"

namespace {

const sc_core::sc_time kPeriod(10, sc_core::SC_NS);

// Records, at each edge, the cycle and the reset input it sees.
class Recorder : public rtl::ClockedBlock {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  sc_core::sc_in<bool> reset{"reset"};
  std::vector<std::pair<long long, bool>> seen;
  explicit Recorder(sc_core::sc_module_name name) : ClockedBlock(name, clk) {}
  void tick() override {
    seen.emplace_back(static_cast<long long>(sc_core::sc_time_stamp() / kPeriod), reset.read());
  }
};

TEST(EdgeClockDirect, TicksAtTheCyclesAndWithTheResetAnSccClockShows) {
  sc_core::sc_signal<bool> reset("reset");
  sc_core::sc_clock reference_clk("reference_clk", kPeriod, 0.5, sc_core::SC_ZERO_TIME, true);
  Recorder reference("reference");  // its own process on the sc_clock
  reference.clk(reference_clk);
  reference.reset(reset);
  tb::EdgeClock direct_clk("direct_clk", kPeriod);
  Recorder direct("direct");
  direct.clk(direct_clk);
  direct.reset(reset);
  direct.clockedByParent();
  direct_clk.tickDirectly({&direct});
  // The trap deferNextEdge() avoids: the same clock without it sees each reset write one edge late.
  tb::EdgeClock undeferred_clk("undeferred_clk", kPeriod);
  Recorder undeferred("undeferred");
  undeferred.clk(undeferred_clk);
  undeferred.reset(reset);
  undeferred.clockedByParent();
  undeferred_clk.tickDirectly({&undeferred});

  const auto drive = [&](bool on) {
    reset.write(on);
    direct_clk.deferNextEdge();
  };
  drive(true);
  sc_core::sc_start(2 * kPeriod);
  drive(false);
  sc_core::sc_start(3 * kPeriod);
  drive(true);
  sc_core::sc_start(1 * kPeriod);
  drive(false);
  sc_core::sc_start(4 * kPeriod);

  ASSERT_EQ(reference.seen.size(), 10u);
  EXPECT_EQ(direct.seen, reference.seen);
  EXPECT_EQ(reference.seen[2], std::make_pair(2LL, false));  // the write between sc_starts, seen at once
  EXPECT_EQ(reference.seen[5], std::make_pair(5LL, true));
  ASSERT_EQ(undeferred.seen.size(), reference.seen.size());
  EXPECT_EQ(undeferred.seen[2], std::make_pair(2LL, true));  // one edge late without the deferral
  EXPECT_NE(undeferred.seen, reference.seen);
}

class Waiter : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  explicit Waiter(sc_core::sc_module_name name) : sc_module(name) {
    SC_HAS_PROCESS(Waiter);
    SC_METHOD(wake);
    sensitive << clk.pos();
  }

 private:
  void wake() {}
};

TEST(EdgeClockDirect, AProcessWaitingForTheEdgeIsRefused) {
  tb::EdgeClock clk("clk", kPeriod);
  Recorder ticked("ticked");
  sc_core::sc_signal<bool> reset("reset");
  ticked.clk(clk);
  ticked.reset(reset);
  ticked.clockedByParent();
  clk.tickDirectly({&ticked});
  Waiter waiter("waiter");
  waiter.clk(clk);
  try {
    sc_core::sc_start(kPeriod);
    FAIL() << "a process waited for the edges of a clock that ticks its blocks directly";
  } catch (const sc_core::sc_report& r) {
    EXPECT_NE(std::string(r.what()).find("clk: the clock ticks its blocks directly"), std::string::npos) << r.what();
  }
}

}  // namespace
