#include "fault_injector.hpp"

namespace tb {

using Kind = OutputFault::Kind;

FaultInjector::FaultInjector(sc_core::sc_module_name name, OutputFault fault, sc_core::sc_time period)
    : sc_module(name), fault_(fault), period_(period) {
  SC_HAS_PROCESS(FaultInjector);
  SC_METHOD(tick);
  sensitive << clk.pos();
  dont_initialize();
  SC_METHOD(drive);
  sensitive << dut_data << dut_invalid << dut_valid << dut_sop << dut_eop << ready << armed_ << duplicating_
            << changing_ << stalled_;
}

FaultInjector::Beat FaultInjector::dutBeat() const {
  return Beat{dut_data.read(), dut_invalid.read(), dut_sop.read(), dut_eop.read()};
}

bool FaultInjector::qualifies(const Beat& b) const {
  switch (fault_.kind) {
    case Kind::kCorruptValue: return !b.invalid;
    case Kind::kDirtyInvalidBeat: return b.invalid;
    case Kind::kSetSop: return !b.sop;
    case Kind::kClearSop: return b.sop;
    case Kind::kSetEop: return !b.eop;
    case Kind::kClearEop: return b.eop;
    default: return true;
  }
}

void FaultInjector::tick() {
  const long long cycle = static_cast<long long>(sc_core::sc_time_stamp() / period_);
  const bool done = fault_cycle_ >= 0;
  if (changing_.read()) changing_.write(false);
  if (duplicating_.read()) {
    if (ready.read()) duplicating_.write(false);  // the copy moved
  } else if (armed_.read() && dut_valid.read()) {
    const Beat b = dutBeat();
    if (fault_.kind == Kind::kChangeWhileStalled) {
      if (!ready.read()) {  // the beat waits: change it during the next cycle
        changing_.write(true);
        fault_cycle_ = cycle + 1;
      }
    } else if (ready.read() && qualifies(b)) {  // the target beat moved at this edge
      fault_cycle_ = cycle;
      if (fault_.kind == Kind::kDuplicateBeat) {
        held_ = b;
        duplicating_.write(true);
      }
    }
  }
  if (fault_.kind == Kind::kStallForever) {
    if (!stalled_.read() && cycle + 1 >= fault_.at_cycle) {
      stalled_.write(true);
      fault_cycle_ = cycle + 1;
    }
    return;
  }
  armed_.write(!done && fault_cycle_ < 0 && cycle + 1 >= fault_.at_cycle);
}

void FaultInjector::drive() {
  Beat b = dutBeat();
  bool v = dut_valid.read();
  bool r = ready.read();
  if (stalled_.read()) {
    v = false;
    r = false;
  } else if (duplicating_.read()) {
    b = held_;
    v = true;
    r = false;
  } else if (changing_.read()) {
    b.data ^= 1;
  } else if (armed_.read() && v && r && qualifies(b)) {  // the target beat moves at the next edge
    switch (fault_.kind) {
      case Kind::kCorruptValue: b.data ^= 1; break;
      case Kind::kFlipValidity: b.invalid = !b.invalid; break;
      case Kind::kDirtyInvalidBeat: b.data = 1; break;
      case Kind::kDropBeat: v = false; break;
      case Kind::kSetSop: b.sop = true; break;
      case Kind::kClearSop: b.sop = false; break;
      case Kind::kSetEop: b.eop = true; break;
      case Kind::kClearEop: b.eop = false; break;
      default: break;
    }
  }
  data.write(b.data);
  invalid.write(b.invalid);
  sop.write(b.sop);
  eop.write(b.eop);
  valid.write(v);
  dut_ready.write(r);
}

}  // namespace tb
