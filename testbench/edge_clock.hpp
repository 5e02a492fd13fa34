// EdgeClock: the testbench's clock when no waveform is traced. Every process sensitive to its rising edge sees
// the same edges at the same times as with an sc_clock of the same period whose first rising edge is at 0, but
// there is no falling edge: the kernel takes one timed step per cycle instead of two and updates no clock
// signal. No block of the design or the testbench uses the falling edge or the clock's level. Its level reads
// high throughout, so a traced run (where the waveform should show the clock) uses sc_clock instead.
#pragma once

#include <systemc>

namespace tb {

class EdgeClock : public sc_core::sc_module, public sc_core::sc_signal_in_if<bool> {
 public:
  EdgeClock(const sc_core::sc_module_name& name, const sc_core::sc_time& period) : sc_module(name), period_(period) {
    SC_HAS_PROCESS(EdgeClock);
    SC_METHOD(edge);  // first run at time 0: the first rising edge
  }

  const sc_core::sc_event& default_event() const override { return posedge_; }
  const sc_core::sc_event& value_changed_event() const override { return posedge_; }
  const sc_core::sc_event& posedge_event() const override { return posedge_; }
  const sc_core::sc_event& negedge_event() const override { return never_; }
  const bool& read() const override { return high_; }
  const bool& get_data_ref() const override { return high_; }
  bool event() const override { return posedge(); }
  bool posedge() const override { return edge_delta_ == sc_core::sc_delta_count(); }
  bool negedge() const override { return false; }

 private:
  void edge() {
    // As an sc_clock's edge: the processes waiting for it run one delta later, after the update phase, so they see
    // what the testbench wrote between two sc_start calls (reset) exactly as with sc_clock.
    edge_delta_ = sc_core::sc_delta_count() + 1;
    posedge_.notify(sc_core::SC_ZERO_TIME);
    next_trigger(period_);
  }

  sc_core::sc_time period_;
  sc_core::sc_event posedge_{"posedge"};
  sc_core::sc_event never_{"negedge"};
  bool high_ = true;
  sc_dt::uint64 edge_delta_ = ~sc_dt::uint64{0};
};

}  // namespace tb
