// Avalon-ST port bundles: the wires of one stream (stream.hpp states the transfer rules) declared once, for the
// block that writes it, the block that reads it, a checker that watches it and the signals that join them, and
// bound in one call instead of port by port.
//
//   AvalonSt<Data, Fwd, Bwd>: data, valid, startofpacket (sop), endofpacket (eop) of kind Fwd, ready of kind Bwd.
//   StreamIn<Data>      a reader's ports (sc_in, ready sc_out)     StreamOut<Data>   a writer's ports
//   StreamWatch<Data>   a monitor's ports (all sc_in)              StreamWires<Data> the signals between them
//   Disparity*          the same with the disparity stream's disp_invalid beside the data (rule 7)
//
// Each wire is named prefix + "data", "valid", "ready", "sop", "eop" (and "invalid"), the names the ports had one
// by one, so waveforms and the kernel's names are unchanged.
#pragma once

#include <cstdint>
#include <string>

#include <systemc>

#include "port_view.hpp"

namespace rtl {

template <typename T>
using InPort = ViewIn<T>;
template <typename T>
using OutPort = ViewOut<T>;
template <typename T>
using Wire = sc_core::sc_signal<T>;

template <typename Data, template <typename> class Fwd, template <typename> class Bwd>
struct AvalonSt {
  explicit AvalonSt(const std::string& prefix)
      : data((prefix + "data").c_str()),
        valid((prefix + "valid").c_str()),
        ready((prefix + "ready").c_str()),
        sop((prefix + "sop").c_str()),
        eop((prefix + "eop").c_str()) {}

  Fwd<Data> data;
  Fwd<bool> valid;
  Bwd<bool> ready;
  Fwd<bool> sop, eop;

  // Binds each port to the same wire of `other`: a bundle of signals, or the enclosing module's ports.
  template <typename Other>
  void bind(Other& other) {
    data(other.data);
    valid(other.valid);
    ready(other.ready);
    sop(other.sop);
    eop(other.eop);
  }
  // Adds the wires to a trace file as prefix + each wire's name, in the order data, valid, ready, sop, eop.
  void trace(sc_core::sc_trace_file* tf, const std::string& prefix) const {
    sc_core::sc_trace(tf, data, prefix + "data");
    traceHandshake(tf, prefix);
  }

 protected:
  void traceHandshake(sc_core::sc_trace_file* tf, const std::string& prefix) const {
    sc_core::sc_trace(tf, valid, prefix + "valid");
    sc_core::sc_trace(tf, ready, prefix + "ready");
    sc_core::sc_trace(tf, sop, prefix + "sop");
    sc_core::sc_trace(tf, eop, prefix + "eop");
  }
};

// The disparity stream: disp_invalid travels with the data (stream.hpp, rule 7).
template <template <typename> class Fwd, template <typename> class Bwd>
struct DisparitySt : AvalonSt<std::uint16_t, Fwd, Bwd> {
  using Base = AvalonSt<std::uint16_t, Fwd, Bwd>;
  explicit DisparitySt(const std::string& prefix) : Base(prefix), invalid((prefix + "invalid").c_str()) {}

  Fwd<bool> invalid;

  template <typename Other>
  void bind(Other& other) {
    Base::bind(other);
    invalid(other.invalid);
  }
  // In the order data, invalid, valid, ready, sop, eop.
  void trace(sc_core::sc_trace_file* tf, const std::string& prefix) const {
    sc_core::sc_trace(tf, this->data, prefix + "data");
    sc_core::sc_trace(tf, invalid, prefix + "invalid");
    Base::traceHandshake(tf, prefix);
  }
};

template <typename Data>
using StreamIn = AvalonSt<Data, InPort, OutPort>;
template <typename Data>
using StreamOut = AvalonSt<Data, OutPort, InPort>;
template <typename Data>
using StreamWatch = AvalonSt<Data, InPort, InPort>;
template <typename Data>
using StreamWires = AvalonSt<Data, Wire, Wire>;

using DisparityIn = DisparitySt<InPort, OutPort>;
using DisparityOut = DisparitySt<OutPort, InPort>;
using DisparityWatch = DisparitySt<InPort, InPort>;
using DisparityWires = DisparitySt<Wire, Wire>;

}  // namespace rtl
