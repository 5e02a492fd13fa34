// WtaTree: winner-take-all over the P window costs of a slot, as a pipelined binary comparator tree.
//
// Level l (1 .. ceil(log2 P)) holds ceil(P / 2^l) nodes; node i compares the two nodes 2i (lower disparities)
// and 2i + 1 (higher) of the level below and keeps the higher one when its cost is lower or equal: ties go to
// the larger disparity at every node, so the tree returns the largest disparity among the minimum costs (the
// cv::StereoBM rule). An odd node at the end of a level passes through. Every level is a register stage.
// After the tree, the running-winner register folds the D / P groups of one pixel together with the same rule
// (groups arrive in increasing disparity), so with P < D it keeps the winner across sweeps.
//
// Ports: costs (from SadArray), winner (best disparity so far for the slot's pixel, its cost, the slot).
// Simulation: the tree has no stall and each level is a pure function of the one below, so the root register
// holds, ceil(log2 P) edges after a slot entered, the minimum over that slot's P candidates (the keys below: the
// same choice every node makes). The model computes that minimum once at the input and carries it with the slot
// down a delay line of ceil(log2 P) registers: the same winners at the same cycles as a level-by-level tree, for
// a fraction of the work.
// Latency: ceil(log2 P) + 1 cycles. Cost per node of level l (costBits: aggregatedCostBits, the path sums with
// SGM): a costBits comparator and a (costBits + l - 1)-bit 2:1 mux plus its register (the index bits that vary
// at that level); P - 1 nodes, plus the running-winner register (and its comparator when D / P > 1).
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include <systemc>

#include "clocked_block.hpp"
#include "port_view.hpp"
#include "resources.hpp"
#include "stereo/config.hpp"
#include "stream.hpp"

namespace rtl {

struct Candidate {
  std::uint32_t cost = 0;
  std::uint16_t disparity = 0;
};

// The comparator node: `high` is the candidate with the larger disparity.
inline Candidate wtaNode(const Candidate& low, const Candidate& high) { return high.cost <= low.cost ? high : low; }

// One tree level, combinational: out[i] = wtaNode(in[2i], in[2i + 1]) for n inputs, odd tail passed through;
// returns the number of outputs, ceil(n / 2).
inline int wtaReduceLevel(const Candidate* in, int n, Candidate* out) {
  int i = 0;
  for (; 2 * i + 1 < n; ++i) out[i] = wtaNode(in[2 * i], in[2 * i + 1]);
  if (n % 2 != 0) out[i++] = in[n - 1];
  return i;
}
// The whole tree without registers (for tests and reasoning): recursive halves, lower half first.
Candidate wtaReduce(const Candidate* c, int n);

// The simulation's encoding of a candidate in the tree registers: cost in the high bits, 65535 - disparity in the
// low 16, so the node's rule (lower cost wins, the higher disparity on a tie) is the minimum of two keys — the
// same choice wtaNode makes, in one instruction instead of a compare and a select.
inline std::uint64_t wtaKey(std::uint32_t cost, int disparity) {
  return (static_cast<std::uint64_t>(cost) << 16) | static_cast<std::uint64_t>(0xFFFF - disparity);
}
inline Candidate wtaCandidate(std::uint64_t key) {
  return Candidate{static_cast<std::uint32_t>(key >> 16), static_cast<std::uint16_t>(0xFFFF - (key & 0xFFFF))};
}
// One tree level over keys (as wtaReduceLevel); returns ceil(n / 2).
inline int wtaReduceKeys(const std::uint64_t* in, int n, std::uint64_t* out) {
  int i = 0;
  for (; 2 * i + 1 < n; ++i) out[i] = in[2 * i + 1] <= in[2 * i] ? in[2 * i + 1] : in[2 * i];
  if (n % 2 != 0) out[i++] = in[n - 1];
  return i;
}
// The whole tree's choice over n costs of disparities first, first + 1, ...: the lowest cost, the largest
// disparity among equals (what wtaReduce returns), as a key. One pass of 32-bit minimums (which vectorise) over
// (cost << 8) | (255 - u): needs n <= 256 and costs below 2^23 (the largest window's costs have 18 bits).
// Defined in wta_tree.cpp, built for AVX2 (8 minimums per instruction) and for baseline x86-64 (SSE2 has no
// 32-bit minimum), chosen when the program loads.
std::uint64_t wtaMinKey(const std::uint32_t* cost, int n, int first);

class WtaTree : public ClockedBlock {
 public:
  static int latency(const stereo::PipelineConfig& config) { return config.wtaLevels() + 1; }

  sc_core::sc_in<bool> clk{"clk"};
  ViewIn<bool> reset{"reset"};
  ViewIn<CostBeat> costs{"costs"};
  ViewOut<WinnerBeat> winner{"winner"};

  WtaTree(sc_core::sc_module_name name, const stereo::PipelineConfig& config);
  void tick() override;  // one rising edge of clk (see ClockedBlock)

  int comparatorNodes() const;
  // Estimated cost on a Cyclone II (resources.hpp); formula in wta_tree.cpp.
  Resources estimate() const;
  void trace(sc_core::sc_trace_file* tf) const;

 private:
  int parallel_units_;
  int levels_;
  // The delay line standing for the tree's levels: entry i holds a slot and the minimum key of its costs, a ring
  // whose entry at head_ is the root register (written levels_ edges ago).
  std::vector<std::uint64_t> level_key_;
  std::vector<Slot> level_slot_;
  int head_ = 0;
  std::vector<std::uint64_t> leaves_;              // the tree's P inputs (sizes the estimate)
  WinnerBeat out_;                             // running-winner register (drives winner)
  stereo::PipelineConfig config_;              // for estimate()
};

}  // namespace rtl
