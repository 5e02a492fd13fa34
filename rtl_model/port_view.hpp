// ViewIn<T>, ViewOut<T>: sc_in<T> and sc_out<T> whose read() needs no virtual call. A plain port's read() asks the
// bound channel through its interface (an out-of-line virtual call for sc_signal<bool>, whose code lives in the
// SystemC library); these ports take, once binding is complete (end_of_elaboration), the address of the value the
// channel's read() returns and read it there from then on. For a block that reads several ports at every edge
// this is most of its per-cycle cost.
//
// The assumption: the bound channel's read() returns a reference to its current value, at one address for the
// channel's life, updated in place. IEEE 1666-2011 (6.4.7) specifies sc_signal::read() as returning "a reference
// to the current value of the signal instance"; sc_clock is an sc_signal<bool>; tb::EdgeClock returns a member.
// A channel that returned a temporary or moved its value would break this: bind these ports to signals only.
//
// Writes and events go through the interface as before. read() before the end of elaboration is invalid (as it is
// for a plain port: nothing is bound yet). They bind, trace and name themselves as the ports they derive from.
#pragma once

#include <systemc>

namespace rtl {

template <typename T>
class ViewIn : public sc_core::sc_in<T> {
 public:
  using sc_core::sc_in<T>::sc_in;

  // Hides sc_in<T>::read() (not virtual): a call through a plain sc_in<T>& still takes the interface's way.
  const T& read() const { return *value_; }
  operator const T&() const { return *value_; }

 protected:
  void end_of_elaboration() override {
    sc_core::sc_in<T>::end_of_elaboration();
    value_ = &(*this)->read();
  }

 private:
  const T* value_ = nullptr;
};

template <typename T>
class ViewOut : public sc_core::sc_out<T> {
 public:
  using sc_core::sc_out<T>::sc_out;
  using sc_core::sc_out<T>::operator=;

  const T& read() const { return *value_; }
  operator const T&() const { return *value_; }

 protected:
  void end_of_elaboration() override {
    sc_core::sc_out<T>::end_of_elaboration();
    value_ = &(*this)->read();
  }

 private:
  const T* value_ = nullptr;
};

}  // namespace rtl
