// FaultInjector (test-only): sits on the disparity stream between the DUT and the sink and output monitor, and breaks
// the stream once, on purpose, so the tests can see each checker fire: the scoreboard (a wrong value or validity, a
// dropped or duplicated beat), the output monitor (startofpacket or endofpacket misplaced, data changed while the
// beat waits) and the watchdog (the stream stalls for good). Elaborated only when SimOptions::output_fault is set,
// which stereo_tb never does; without it the DUT's ports are bound to the sink's wires directly.
//
// The fault hits the first beat that moves at an edge at or after `at_cycle` and qualifies for it (a valid pixel
// for kCorruptValue, a beat without startofpacket for kSetSop, ...); faultCycle() is that edge (for
// kChangeWhileStalled the edge at which the monitor sees the change, for kStallForever the first stalled edge).
#pragma once

#include <cstdint>

#include <systemc>

namespace tb {

struct OutputFault {
  enum class Kind {
    kNone,
    kCorruptValue,        // disp_data of a valid pixel off by one bit
    kFlipValidity,        // disp_invalid inverted
    kDirtyInvalidBeat,    // disp_data not 0 on a beat flagged invalid
    kDropBeat,            // the DUT sees the beat move, the sink never does
    kDuplicateBeat,       // the sink receives the beat twice (the DUT is held for a cycle)
    kSetSop,              // startofpacket on a beat that is not a frame's first
    kClearSop,            // no startofpacket on a frame's first beat
    kSetEop,              // endofpacket on a beat that is not a frame's last
    kClearEop,            // no endofpacket on a frame's last beat
    kChangeWhileStalled,  // disp_data changes while valid is high and ready low
    kStallForever,        // from at_cycle on nothing moves: valid low to the sink, ready low to the DUT
  };
  Kind kind = Kind::kNone;
  long long at_cycle = 0;
};

class FaultInjector : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  // From the DUT.
  sc_core::sc_in<std::uint16_t> dut_data{"dut_data"};
  sc_core::sc_in<bool> dut_invalid{"dut_invalid"}, dut_valid{"dut_valid"}, dut_sop{"dut_sop"}, dut_eop{"dut_eop"};
  sc_core::sc_out<bool> dut_ready{"dut_ready"};
  // To the sink and the output monitor.
  sc_core::sc_out<std::uint16_t> data{"data"};
  sc_core::sc_out<bool> invalid{"invalid"}, valid{"valid"}, sop{"sop"}, eop{"eop"};
  sc_core::sc_in<bool> ready{"ready"};

  FaultInjector(sc_core::sc_module_name name, OutputFault fault, sc_core::sc_time period);

  // The edge at which the fault took effect; -1 while it has not.
  long long faultCycle() const { return fault_cycle_; }

 private:
  struct Beat {
    std::uint16_t data = 0;
    bool invalid = false, sop = false, eop = false;
  };
  Beat dutBeat() const;
  bool qualifies(const Beat& b) const;
  void tick();   // clocked: the fault's state
  void drive();  // combinational: the stream the sink sees and the ready the DUT sees

  OutputFault fault_;
  sc_core::sc_time period_;
  long long fault_cycle_ = -1;
  Beat held_;  // the duplicated beat
  sc_core::sc_signal<bool> armed_{"armed"};        // the next qualifying beat to move is the one to break
  sc_core::sc_signal<bool> duplicating_{"duplicating"};
  sc_core::sc_signal<bool> changing_{"changing"};  // kChangeWhileStalled: this cycle the held beat's data changes
  sc_core::sc_signal<bool> stalled_{"stalled"};
};

}  // namespace tb
