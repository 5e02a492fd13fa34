// SadUnit: one physical SAD unit. In each slot it evaluates one disparity d = g P + u (u its index, g the
// slot's disparity group) in the incremental column-sum form of optimised FPGA designs:
//   column cost  C_d(x) = sum over the w rows of |L(x, row) - R(x - d, row)|   (w absolute differences + adder tree)
//   window cost  S_d(x) = S_d(x - 1) + C_d(x) - C_d(x - w)                     (one add, one subtract)
// which equals the full w x w SAD of the window centred on column x - r. Each group keeps its own running sum and
// its last w column costs, so with D / P groups the unit serves D / P disparities time-multiplexed.
// The running sums wrap at costBits like the hardware's registers: the sum of the last w column costs is exact
// once the window holds w real columns, whatever came before.
// Registers: column-cost register, window-sum register per group, w column costs per group (a shift register
// on the FPGA, a ring with a shared address counter here).
// Latency: 2 cycles (column cost register, then window sum register), driven by SadArray's process.
// Cost: w 8-bit absolute differences, a w-input adder tree (columnCostBits wide), one add and one subtract of
// costBits; (D / P) x (costBits + w x columnCostBits) bits of storage.
#pragma once

#include <cstdint>
#include <vector>

#include <systemc>

#include "resources.hpp"
#include "stereo/config.hpp"
#include "window_registers.hpp"

namespace rtl {

class SadUnit : public sc_core::sc_module {
 public:
  SadUnit(sc_core::sc_module_name name, const stereo::PipelineConfig& config, int index);

  // Clock edge, stage 1: the column cost of disparity d from the window registers.
  void computeColumnCost(const WindowRegisters& window, int d) {
    const std::uint8_t* l = window.leftColumn();
    const std::uint8_t* r = window.rightColumn(d);
    // All lanes of the column bus: lanes beyond the window are 0 on both sides (and vectorise well).
    std::uint32_t sum = 0;
    for (int k = 0; k < kColumnLanes; ++k) {
      const int diff = static_cast<int>(l[k]) - static_cast<int>(r[k]);
      sum += static_cast<std::uint32_t>(diff < 0 ? -diff : diff);
    }
    column_cost_ = sum;
  }
  // Clock edge, stage 2: fold the registered column cost into group g's window sum; returns the new sum.
  // `oldest` is the history address of the column cost leaving the window: every unit's history of group g is
  // written in the same slots, so SadArray keeps the one address counter they share.
  std::uint32_t accumulate(int group, int oldest) {
    std::uint32_t* state = &state_[static_cast<std::size_t>(group) * stride_];  // [sum, history 0 .. w - 1]
    std::uint32_t& history = state[1 + oldest];
    state[0] = (state[0] + column_cost_ - history) & cost_mask_;
    history = column_cost_;
    return state[0];
  }
  void clear();

  int index() const { return index_; }
  long long registerBits(const stereo::PipelineConfig& config) const;
  // Estimated cost on a Cyclone II (resources.hpp); formula in sad_unit.cpp.
  Resources estimate() const;
  void trace(sc_core::sc_trace_file* tf) const;

 private:
  int index_;
  int window_;
  std::uint32_t cost_mask_;
  std::uint32_t column_cost_ = 0;
  int stride_;                          // window + 1
  std::vector<std::uint32_t> state_;    // per group: the window-sum register, then the w column costs (a ring)
  stereo::PipelineConfig config_;       // for estimate()
};

}  // namespace rtl
