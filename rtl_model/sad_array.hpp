// SadArray: the window registers and the P parallel SAD units, all clocked by one edge function (the units are
// registers and adders inside this block). The units' registers are kept as arrays across units (element u of
// each array is unit u's register), so each pipeline stage is one loop over P that the compiler vectorises; the
// column cost sums only the lanes that can hold the window (16 for w <= 16), the others being 0.
//
// Ports: left_column, right_column (from the two LineBuffers, same slot), costs (P window costs + slot).
// Pipeline, 3 register stages = latency 3 cycles:
//   1. window registers load the new columns (slots with new_column);
//   2. each unit's column-cost register, for disparity g P + u of the slot's group g;
//   3. each unit's window-sum register -> costs.
// Slots without work pass through and leave the units untouched.
// Cost: see WindowRegisters and SadUnit; P units.
// Census cost (MatchingCost, the one cost-function parameter of the array and its units): stage 1 takes the
// census columns (left_census, right_census) into the window registers, stage 2's lanes are Hamming distances
// (SadUnit); same pipeline, same latency. In SAD mode the census ports stay unbound.
#pragma once

#include <systemc>

#include "clocked_block.hpp"
#include "port_view.hpp"
#include "resources.hpp"
#include "sad_unit.hpp"
#include "stereo/config.hpp"
#include "stream.hpp"
#include "window_registers.hpp"

namespace rtl {

class SadArray : public ClockedBlock {
 public:
  static constexpr int kLatency = 3;

  sc_core::sc_in<bool> clk{"clk"};
  ViewIn<bool> reset{"reset"};
  ViewIn<ColumnBeat> left_column{"left_column"};
  ViewIn<ColumnBeat> right_column{"right_column"};
  ViewOut<CostBeat> costs{"costs"};
  OptionalIn<CensusColumnBeat> left_census{"left_census"};
  OptionalIn<CensusColumnBeat> right_census{"right_census"};

  WindowRegisters window;
  sc_core::sc_vector<SadUnit> units;

  SadArray(sc_core::sc_module_name name, const stereo::PipelineConfig& config);
  SadArray(sc_core::sc_module_name name, const stereo::PipelineConfig& config, MatchingCost cost);
  void tick() override;  // one rising edge of clk (see ClockedBlock)

  long long registerBits() const;
  // Estimated cost on a Cyclone II: the window registers, the P units and the slot's three pipeline stages.
  Resources estimate() const;
  void trace(sc_core::sc_trace_file* tf) const;

 private:
  void clear();
  void computeColumnCosts(int first_disparity);
  void computeHammingColumnCosts(int first_disparity);
  void accumulate(int group);
  void tickCensus();

  stereo::PipelineConfig config_;
  const MatchingCost cost_;
  const int parallel_units_;
  const int lanes_;                    // column-bus lanes the column cost adds: 16 or kColumnLanes
  const std::uint32_t cost_mask_;      // window sums wrap at costBits, like the hardware's registers
  Slot stage1_slot_;
  Slot stage2_slot_;
  std::vector<int> history_address_;   // per group: the units' shared column-cost history address
  // The units' registers, unit u at element u of each array of P:
  std::vector<std::uint32_t> column_cost_;  // stage 2: column-cost register
  std::vector<std::uint32_t> state_;        // per group g: window-sum register, then its w column costs (a ring):
                                            // state_[(g (w + 1) + 0) P + u] and state_[(g (w + 1) + 1 + k) P + u]
  CostBeat out_;  // stage-3 register (drives costs)
};

}  // namespace rtl
