// tb::StreamMonitor alone, with its own process, on an sc_clock (falling edges and all), through several sc_start
// calls of odd lengths and a reset between them: the cycle it gives each beat and each violation is the kernel's
// time over the period at that edge. The monitor takes the cycle only when it needs it, from the kernel's time
// read in place (stream_monitor.hpp); this is the check that it is the same number. One simulation per process.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include <systemc>

#include "stream_monitor.hpp"

namespace {

constexpr int kFrameBeats = 4;
const sc_core::sc_time kPeriod(10, sc_core::SC_NS);

long long nowCycle() { return static_cast<long long>(sc_core::sc_time_stamp() / kPeriod); }

// Writes a beat at every edge outside reset, valid high, data = the edge's cycle, frames of kFrameBeats from the
// first edge after reset; at the first edge from break_at on where a frame's second beat goes out it raises
// endofpacket there (a violation the monitor must report one edge later, when the beat moves).
struct Driver : sc_core::sc_module {
  sc_core::sc_in<bool> clk{"clk"};
  sc_core::sc_in<bool> reset{"reset"};
  sc_core::sc_out<std::uint16_t> data{"data"};
  sc_core::sc_out<bool> valid{"valid"}, sop{"sop"}, eop{"eop"};
  long long break_at = -1;
  long long broke_at = -1;  // the edge that wrote the bad beat

  explicit Driver(const sc_core::sc_module_name& name) : sc_module(name) {
    SC_HAS_PROCESS(Driver);
    SC_METHOD(edge);
    sensitive << clk.pos();
    dont_initialize();
  }

 private:
  void edge() {
    if (reset.read()) {
      valid.write(false);
      beat_ = 0;
      return;
    }
    const long long c = nowCycle();
    const int in_frame = static_cast<int>(beat_ % kFrameBeats);
    const bool breaks = break_at >= 0 && broke_at < 0 && c >= break_at && in_frame == 1;
    if (breaks) broke_at = c;
    data.write(static_cast<std::uint16_t>(c));
    valid.write(true);
    sop.write(in_frame == 0);
    eop.write(in_frame == kFrameBeats - 1 || breaks);
    ++beat_;
  }
  long long beat_ = 0;
};

struct Beat {
  long long cycle;
  long long kernel_cycle;  // the kernel's time over the period when the monitor handed the beat over
  std::uint16_t data;
};

TEST(StreamMonitorCycle, IsTheKernelTimeOverThePeriodAcrossStartsAndAReset) {
  sc_core::sc_clock clk("clk", kPeriod, 0.5, sc_core::SC_ZERO_TIME, true);
  sc_core::sc_signal<bool> reset{"reset"}, valid{"valid"}, ready{"ready"}, sop{"sop"}, eop{"eop"}, flag{"flag"};
  sc_core::sc_signal<std::uint16_t> data{"data"};
  Driver driver("driver");
  driver.clk(clk);
  driver.reset(reset);
  driver.data(data);
  driver.valid(valid);
  driver.sop(sop);
  driver.eop(eop);
  driver.break_at = 200;

  std::vector<Beat> beats;
  std::vector<tb::Violation> violations;
  tb::StreamMonitor<std::uint16_t> monitor(
      "monitor", std::vector<long long>(200, kFrameBeats), kPeriod,
      [&beats](long long cycle, int, long long, const std::uint16_t& d, bool) {
        beats.push_back({cycle, nowCycle(), d});
      },
      violations);
  monitor.clk(clk);
  monitor.reset(reset);
  monitor.stream.data(data);
  monitor.stream.valid(valid);
  monitor.stream.ready(ready);
  monitor.stream.sop(sop);
  monitor.stream.eop(eop);
  monitor.flag(flag);
  ASSERT_TRUE(monitor.hasOwnProcess());

  ready.write(true);
  reset.write(true);
  sc_core::sc_start(25, sc_core::SC_NS);
  reset.write(false);
  sc_core::sc_start(343, sc_core::SC_NS);
  sc_core::sc_start(1, sc_core::SC_NS);
  // A reset in the middle of a frame: the monitor then expects the next frame's first beat.
  reset.write(true);
  sc_core::sc_start(47, sc_core::SC_NS);
  monitor.resyncTo(monitor.frame() + 1);
  reset.write(false);
  sc_core::sc_start(2000, sc_core::SC_NS);

  ASSERT_GT(beats.size(), 150u);
  for (const Beat& b : beats) {
    EXPECT_EQ(b.cycle, b.kernel_cycle);
    EXPECT_EQ(b.cycle, b.data + 1LL) << "a beat moves one edge after the edge that wrote it";
  }
  ASSERT_GE(driver.broke_at, 200);
  ASSERT_EQ(violations.size(), 1u);
  EXPECT_EQ(violations[0].rule, "endofpacket before the frame's last beat");
  EXPECT_EQ(violations[0].cycle, driver.broke_at + 1);
}

}  // namespace
