// SgmAggregation: semi-global aggregation (PipelineConfig sad.sgm()) between the SadArray and the WtaTree. It takes
// the SadArray's window costs C(p, d), P per slot in D / P groups, and drives a cost bus of the same form that
// carries the path sum S(p, d) instead, in the same group order, every beat's slot delayed by latency(). The
// WtaTree, the LrCheck (which reads the cost bus for the right disparities) and hence the MedianFilter work on S
// unchanged, at PipelineConfig::aggregatedCostBits() wide.
//
// Per pixel, in register stages (edges counted from the one at which the pixel's last group is on the input bus):
//   0. the collect register C(p, 0 .. D - 1) loads group by group (as CostVectorStore's pixel register); at the
//      last group the row paths read the word of column xc + 1 (SgmPathUnit);
//   1. each path unit's D cells load its L register with L_r(p, .) (SgmPathUnit states the recursion, the
//      L path's one-cycle loop at D / P = 1 and the row memories);
//   2. the sum register S(p, d) = sum over the paths of L_r(p, d) (an adder tree per d); the row paths write
//      L_r(p), M_r(p) at column xc; the L path's M register loads (D / P >= 2);
//   3 .. 2 + D / P. the output register takes group g's P sums S(p, g P .. g P + P - 1) at edge 3 + g.
// Group g of a pixel enters at edge g - (D / P - 1) and leaves at edge 3 + g: the latency is D / P + 3 cycles for
// every slot (a slot-control delay line of D / P + 2 registers beside the datapath). The FrameController issues
// a pixel's D / P slots back to back (an emitting pixel waits for its credit before its first group), so the
// groups of one pixel are always consecutive and the sums of pixel p are in S when its groups leave; the next
// pixel's sums load S at the edge its last group leaves, so one S register suffices (no double buffer). The
// cycles per frame do not change: still D / P slots per pixel.
// Boundaries: the slot carries the centre column xc (its raster position, so the first R slots of a row centre
// on the row before) and, per path, whether q lies in this frame's valid region V (Slot::sgm_region, set by the
// FrameController); outside it L_r = C, so no stale word (of a previous, wider or reset frame) is ever used.
// Ports: costs (SadArray), aggregated (to WtaTree and LrCheck).
// Latency: D / P + 3 cycles. Cost: the path units (SgmPathUnit), the collect register D costBits, per d an adder
// tree of the paths' L (sgmPathBits wide) into the S register (aggregatedCostBits), the output register as a
// D / P : 1 select of P sums, the slot-control delay line and the two stage registers' control bits (estimate()).
#pragma once

#include <cstdint>
#include <vector>

#include <systemc>

#include "clocked_block.hpp"
#include "port_view.hpp"
#include "resources.hpp"
#include "sgm_path_unit.hpp"
#include "stereo/config.hpp"
#include "stream.hpp"

namespace rtl {

// The WtaTree's keys (wtaMinKey) need costs below 2^23: S is at most 4 (maxCost + P2), with the largest window
// and per-pixel cost of the design.
static_assert(4ull * (static_cast<unsigned long long>(stereo::Limits::kMaxWindow) * stereo::Limits::kMaxWindow * 255u +
                      stereo::SadConfig::kMaxSgmP2) < (1ull << 23),
              "the largest SGM path sum must fit the winner-take-all's 23-bit keys");

class SgmAggregation : public ClockedBlock {
 public:
  static int latency(const stereo::PipelineConfig& config) { return config.sweeps() + 3; }

  sc_core::sc_in<bool> clk{"clk"};
  ViewIn<bool> reset{"reset"};
  ViewIn<CostBeat> costs{"costs"};
  ViewOut<CostBeat> aggregated{"aggregated"};

  SgmAggregation(sc_core::sc_module_name name, const stereo::PipelineConfig& config);
  void tick() override;  // one rising edge of clk (see ClockedBlock)

  const std::vector<SgmPathUnit>& units() const { return units_; }
  long long registerBits() const;
  MemoryFootprint footprint() const;  // the row paths' memories
  // Estimated cost without the path units (StereoTop lists them as a detail line of their own).
  Resources estimateOwn() const;
  Resources estimate() const;  // with the path units
  void trace(sc_core::sc_trace_file* tf) const;

 private:
  void clear();

  stereo::PipelineConfig config_;
  const int disparities_;
  const int parallel_units_;
  const int groups_;
  std::vector<SgmPathUnit> units_;
  std::vector<std::uint32_t> collect_;  // stage 0: C(p, 0 .. D - 1)
  Slot collected_;                      // stage 0's pixel (its last group's slot), work = complete
  Slot pathed_;                         // stage 1's pixel
  std::vector<std::uint32_t> sum_;      // stage 2: S(p, 0 .. D - 1)
  std::vector<Slot> delay_;             // the slot-control delay line, a ring of D / P + 2
  int delay_head_ = 0;
  CostBeat out_;                        // output register (drives aggregated)
};

}  // namespace rtl
