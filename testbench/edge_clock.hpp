// EdgeClock: the testbench's clock when no waveform is traced. Every process sensitive to its rising edge sees
// the same edges at the same times as with an sc_clock of the same period whose first rising edge is at 0, but
// there is no falling edge: the kernel takes one timed step per cycle instead of two and updates no clock
// signal. No block of the design or the testbench uses the falling edge or the clock's level. Its level reads
// high throughout, so a traced run (where the waveform should show the clock) uses sc_clock instead.
//
// Direct mode (tickDirectly): the clock's own process calls the given clocked blocks' tick() at each edge instead
// of waking their processes one delta later, which saves the kernel a process activation and a delta cycle per
// cycle. What the blocks see is the same: they read only signals, whose values at the edge's first delta are the
// ones updated after the previous edge, since nothing else writes between two edges. The exception is a write from
// outside the simulation (the testbench's reset, between two sc_start calls): the kernel updates it only after the
// next evaluation, so after such a write the caller says deferNextEdge() and that edge's blocks run one delta later,
// after the update, exactly when they would run without direct mode. The first edge is always deferred (what was
// written before the simulation started). No process may then wait for the clock's edges, since it would run a
// delta after the blocks the clock ticks: asking for an edge event in direct mode is an error at elaboration.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <systemc>

#include "clocked_block.hpp"

namespace tb {

class EdgeClock : public sc_core::sc_module, public sc_core::sc_signal_in_if<bool> {
 public:
  EdgeClock(const sc_core::sc_module_name& name, const sc_core::sc_time& period) : sc_module(name), period_(period) {
    SC_HAS_PROCESS(EdgeClock);
    SC_METHOD(edge);  // first run at time 0: the first rising edge
  }

  // Direct mode: these blocks (which must be clockedByParent()) tick at each edge, in this order.
  void tickDirectly(std::vector<rtl::ClockedBlock*> blocks) { direct_ = std::move(blocks); }
  // Direct mode: the next edge's blocks run after the update phase (something wrote a signal between sc_starts).
  void deferNextEdge() { defer_ = true; }

  const sc_core::sc_event& default_event() const override { return edgeEvent(); }
  const sc_core::sc_event& value_changed_event() const override { return edgeEvent(); }
  const sc_core::sc_event& posedge_event() const override { return edgeEvent(); }
  const sc_core::sc_event& negedge_event() const override { return never_; }
  const bool& read() const override { return high_; }
  const bool& get_data_ref() const override { return high_; }
  bool event() const override { return posedge(); }
  bool posedge() const override { return edge_delta_ == sc_core::sc_delta_count(); }
  bool negedge() const override { return false; }

 private:
  void edge() {
    if (direct_.empty()) {
      // As an sc_clock's edge: the processes waiting for it run one delta later, after the update phase, so they
      // see what the testbench wrote between two sc_start calls (reset) exactly as with sc_clock.
      edge_delta_ = sc_core::sc_delta_count() + 1;
      posedge_.notify(sc_core::SC_ZERO_TIME);
      next_trigger(period_);
      return;
    }
    if (defer_) {
      defer_ = false;
      next_trigger(sc_core::SC_ZERO_TIME);  // this edge again, one delta later: the time does not advance
      return;
    }
    edge_delta_ = sc_core::sc_delta_count();
    for (rtl::ClockedBlock* b : direct_) b->tick();
    next_trigger(period_);
  }
  const sc_core::sc_event& edgeEvent() const {
    if (!direct_.empty())
      SC_REPORT_ERROR("tb::EdgeClock", (std::string(name()) + ": the clock ticks its blocks directly; no process "
                                                            "may wait for its edges")
                                           .c_str());
    return posedge_;
  }

  std::vector<rtl::ClockedBlock*> direct_;
  bool defer_ = true;  // the first edge: what was written before the simulation started

  sc_core::sc_time period_;
  sc_core::sc_event posedge_{"posedge"};
  sc_core::sc_event never_{"negedge"};
  bool high_ = true;
  sc_dt::uint64 edge_delta_ = ~sc_dt::uint64{0};
};

}  // namespace tb
