// ClockedBlock: the base of every block whose registers load at the rising edge of its clk, all in one
// function, tick(), which reads the block's input ports and writes its output ports.
//
// Alone (a block-level test binds the block's ports and a clock), the block runs tick() in an SC_METHOD of its
// own, sensitive to clk's rising edge. Inside a module that holds several such blocks on one clock (StereoTop),
// that module calls clockedByParent() on each during construction and calls their tick() functions itself from
// its one clocked process, in reverse pipeline order. Nothing a block sees changes: its inputs are still read
// from its ports (signals, whose new values appear only after the edge's evaluation, whoever wrote them first),
// each register still loads once per edge; the kernel just activates one process per edge instead of one per
// block (docs/performance.md measures the difference).
#pragma once

#include <systemc>

namespace rtl {

// Loads an output register from value, writing the port only when the value changes: a write costs the
// simulation kernel an update even when it writes the same value, and the hardware register simply holds.
template <typename Port, typename T>
inline void loadOnChange(Port& port, const T& value) {
  if (port.read() != value) port.write(value);
}

class ClockedBlock : public sc_core::sc_module {
 public:
  // The block's clocked behaviour: one rising edge of clk.
  virtual void tick() = 0;
  // The enclosing module calls tick() at every rising edge: the block creates no process of its own.
  // Call during elaboration (before the simulation starts).
  void clockedByParent() { own_process_ = false; }
  bool hasOwnProcess() const { return own_process_; }

 protected:
  // `clk` is the block's clock port (a member of the derived block, bound later).
  ClockedBlock(const sc_core::sc_module_name& name, sc_core::sc_in<bool>& clk) : sc_module(name), clk_(clk) {}

  void before_end_of_elaboration() override {
    if (!own_process_) return;
    SC_HAS_PROCESS(ClockedBlock);
    SC_METHOD(clockEdge);
    sensitive << clk_.pos();
    dont_initialize();
  }

 private:
  void clockEdge() { tick(); }

  sc_core::sc_in<bool>& clk_;
  bool own_process_ = true;
};

}  // namespace rtl
