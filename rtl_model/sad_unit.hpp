// SadUnit: one physical SAD unit. In each slot it evaluates one disparity d = g P + u (u its index, g the
// slot's disparity group) in the incremental column-sum form of optimised FPGA designs:
//   column cost  C_d(x) = sum over the w rows of |L(x, row) - R(x - d, row)|   (w absolute differences + adder tree)
//   window cost  S_d(x) = S_d(x - 1) + C_d(x) - C_d(x - w)                     (one add, one subtract)
// which equals the full w x w SAD of the window centred on column x - r. Each group keeps its own running sum and
// its last w column costs, so with D / P groups the unit serves D / P disparities time-multiplexed.
// The running sums wrap at costBits like the hardware's registers: the sum of the last w column costs is exact
// once the window holds w real columns, whatever came before.
// Registers: column-cost register, window-sum register per group, w column costs per group (a shift register
// on the FPGA, a ring with a shared address counter here). The simulation keeps them in SadArray, as arrays
// across the P units (unit u's register is element u), so that one loop over P updates every unit.
// Latency: 2 cycles (column cost register, then window sum register), driven by SadArray's clock edge.
// Cost: w 8-bit absolute differences, a w-input adder tree (columnCostBits wide), one add and one subtract of
// costBits; (D / P) x (costBits + w x columnCostBits) bits of storage.
// Census cost (the one cost-function parameter, MatchingCost): the w absolute-difference lanes become Hamming
// lanes, each an XOR of two (c^2 - 1)-bit vectors and its popcount (an adder tree of c^2 - 1 one-bit inputs), i.e.
//   C_d(x) = sum over the w rows of popcount(CL(x, row) ^ CR(x - d, row));
// the rest of the unit (adder tree, window sum, history) is the same, at the census widths of costBits and
// columnCostBits. The XOR shares the LUT of a 2:1 group select (estimate() in sad_unit.cpp).
#pragma once

#include <cstdint>
#include <vector>

#include <systemc>

#include "matching_cost.hpp"
#include "resources.hpp"
#include "stereo/config.hpp"

namespace rtl {

class SadUnit : public sc_core::sc_module {
 public:
  SadUnit(sc_core::sc_module_name name, const stereo::PipelineConfig& config, int index);
  SadUnit(sc_core::sc_module_name name, const stereo::PipelineConfig& config, int index, MatchingCost cost);

  // The unit's registers live in SadArray's arrays across units (one loop over P updates every unit's copy at
  // the edge); SadArray tells the unit where its own two are, for the trace.
  void attachRegisters(const std::uint32_t* column_cost, const std::uint32_t* window_sum_group0) {
    column_cost_ = column_cost;
    window_sum_group0_ = window_sum_group0;
  }

  long long registerBits(const stereo::PipelineConfig& config) const;
  // Estimated cost on a Cyclone II (resources.hpp); formula in sad_unit.cpp.
  Resources estimate() const;
  void trace(sc_core::sc_trace_file* tf) const;

 private:
  const std::uint32_t* column_cost_ = nullptr;
  const std::uint32_t* window_sum_group0_ = nullptr;
  stereo::PipelineConfig config_;       // for estimate()
  MatchingCost cost_;
};

}  // namespace rtl
