// RegisterBus<T>: a bus between two blocks of StereoTop, driven by one block's output register and read by blocks
// that the same process clocks (rtl::ClockedBlock). It is a channel with sc_signal's read/write interface, so the
// blocks keep their sc_in/sc_out ports and a waveform traces it as it would a signal, but it is committed by its
// BusDomain instead of by the SystemC kernel:
//
//   - write() keeps the value as the register's next value and puts the bus on its domain's list (once per edge);
//   - read() returns the current value, the register as it was before this edge, whatever was written;
//   - BusDomain::commit(), called by the clocked process after every block's tick(), loads each written bus.
//
// That is what sc_signal does between the evaluation and the update phase, without the kernel's per-signal work
// (an update request, a virtual update() call, a second comparison and the change stamp for every signal written
// at every edge; docs/performance.md measures it). It holds only because every reader runs in the process that
// commits, after the writer has written and before the commit, and nothing waits for the bus's events: the buses
// have no value-changed events, and asking for one is an error at elaboration.
//
// Writes before the simulation starts (an initial value during elaboration) load the bus at once, as sc_signal's
// initialization phase would.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <systemc>

namespace rtl {

class BusDomain;

class RegisterBusBase {
 public:
  // The domain that commits the bus; attached during elaboration, before the first write of the simulation.
  void committedBy(BusDomain& domain);
  virtual void commit() = 0;

 protected:
  ~RegisterBusBase() = default;
  BusDomain* domain_ = nullptr;
  bool pending_ = false;  // written at this edge, not yet committed
};

// The buses one clocked process writes, loaded together at the end of its edge.
class BusDomain {
 public:
  // Each bus the domain commits is attached once, during elaboration.
  void attach() { written_.push_back(nullptr); }
  // From the first call on, writes wait for commit() (the simulation has started).
  void start() { started_ = true; }
  bool started() const { return started_; }
  // A bus's first write of the edge (a bus is listed at most once, so the list never outgrows the buses).
  void written(RegisterBusBase* bus) { written_[count_++] = bus; }
  void commit() {
    for (std::size_t i = 0; i < count_; ++i) written_[i]->commit();
    count_ = 0;
  }

 private:
  std::vector<RegisterBusBase*> written_;  // the first count_ entries
  std::size_t count_ = 0;
  bool started_ = false;
};

inline void RegisterBusBase::committedBy(BusDomain& domain) {
  domain_ = &domain;
  domain.attach();
}

namespace detail {
[[noreturn]] inline void noBusEvents(const char* bus) {
  SC_REPORT_ERROR("rtl::RegisterBus",
                  (std::string(bus) + ": a register bus has no events (its readers are clocked by the process that "
                                      "commits it); use an sc_signal where a process must wait for a change")
                      .c_str());
  throw std::logic_error("unreachable");  // SC_REPORT_ERROR throws
}
}  // namespace detail

template <typename T>
class RegisterBusIf : public sc_core::sc_object, public sc_core::sc_signal_inout_if<T>, public RegisterBusBase {
 public:
  const T& read() const override { return cur_; }
  const T& get_data_ref() const override { return cur_; }
  void write(const T& value) override {
    if (domain_ != nullptr && domain_->started()) {
      next_ = value;
      if (!pending_) {
        pending_ = true;
        domain_->written(this);
      }
      return;
    }
    if (sc_core::sc_is_running())
      SC_REPORT_ERROR("rtl::RegisterBus", (std::string(name()) + ": written with no started BusDomain").c_str());
    cur_ = next_ = value;
  }
  void commit() override {
    // A beat that owns memory (CostBeat's P costs) trades buffers instead of copying them: next_ then holds the old
    // value, which the writer's next write replaces whole. (A trace refers to cur_'s fields, which stay in place.)
    if constexpr (std::is_trivially_copyable_v<T>)
      cur_ = next_;
    else
      std::swap(cur_, next_);
    pending_ = false;
  }

  const sc_core::sc_event& value_changed_event() const override { detail::noBusEvents(name()); }
  const sc_core::sc_event& default_event() const override { detail::noBusEvents(name()); }
  bool event() const override { detail::noBusEvents(name()); }
  const char* kind() const override { return "rtl::RegisterBus"; }

 protected:
  explicit RegisterBusIf(const char* name) : sc_object(name) {}

 private:
  T cur_{};
  T next_{};
};

template <typename T>
class RegisterBus : public RegisterBusIf<T> {
 public:
  explicit RegisterBus(const char* name) : RegisterBusIf<T>(name) {}
};

// sc_in<bool>'s edge events (pos(), neg()) are not there either.
template <>
class RegisterBus<bool> : public RegisterBusIf<bool> {
 public:
  explicit RegisterBus(const char* name) : RegisterBusIf<bool>(name) {}
  const sc_core::sc_event& posedge_event() const override { detail::noBusEvents(name()); }
  const sc_core::sc_event& negedge_event() const override { detail::noBusEvents(name()); }
  bool posedge() const override { detail::noBusEvents(name()); }
  bool negedge() const override { detail::noBusEvents(name()); }
};

}  // namespace rtl
