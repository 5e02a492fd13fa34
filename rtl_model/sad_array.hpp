// SadArray: the window registers and the P parallel SAD units, all clocked by one process (the units are
// registers and adders inside this block; one process keeps the simulation kernel's work per cycle small).
//
// Ports: left_column, right_column (from the two LineBuffers, same slot), costs (P window costs + slot).
// Pipeline, 3 register stages = latency 3 cycles:
//   1. window registers load the new columns (slots with new_column);
//   2. each unit's column-cost register, for disparity g P + u of the slot's group g;
//   3. each unit's window-sum register -> costs.
// Slots without work pass through and leave the units untouched.
// Cost: see WindowRegisters and SadUnit; P units.
#pragma once

#include <systemc>

#include "resources.hpp"
#include "sad_unit.hpp"
#include "stereo/config.hpp"
#include "stream.hpp"
#include "window_registers.hpp"

namespace rtl {

class SadArray : public sc_core::sc_module {
 public:
  static constexpr int kLatency = 3;

  sc_core::sc_in<bool> clk{"clk"};
  sc_core::sc_in<bool> reset{"reset"};
  sc_core::sc_in<ColumnBeat> left_column{"left_column"};
  sc_core::sc_in<ColumnBeat> right_column{"right_column"};
  sc_core::sc_out<CostBeat> costs{"costs"};

  WindowRegisters window;
  sc_core::sc_vector<SadUnit> units;

  SadArray(sc_core::sc_module_name name, const stereo::PipelineConfig& config);

  long long registerBits() const;
  // Estimated cost on a Cyclone II: the window registers, the P units and the slot's three pipeline stages.
  Resources estimate() const;
  void trace(sc_core::sc_trace_file* tf) const;

 private:
  void tick();

  stereo::PipelineConfig config_;
  Slot stage1_slot_;
  Slot stage2_slot_;
  std::vector<int> history_address_;  // per group: the units' shared column-cost history address
  std::vector<SadUnit*> unit_;        // the units, for the per-cycle loops
  CostBeat out_;  // stage-3 register (drives costs)
};

}  // namespace rtl
