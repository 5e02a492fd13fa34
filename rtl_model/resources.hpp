// Resource estimate of the elaborated pipeline on a Cyclone II: logic elements, registers, M4K blocks, memory
// bits and 18 x 18 embedded multipliers. Each block's estimate() builds its figure from these helpers and its own
// elaborated parameters; StereoTop::estimate() sums the blocks. These are estimates from the architecture, not a
// Quartus fit: every helper states the mapping it assumes.
//
// The Cyclone II logic element (LE) holds one 4-input LUT and one register. Conventions of the helpers:
// - A registered function's register sits in the LE of the LUT that computes it (no extra LE).
// - A register with no logic of its own (a pipeline or shift register) takes one LE whose LUT stays free.
//   Quartus can pack an unrelated LUT into such an LE ("register packing"), so `logic_elements` is an upper
//   estimate; packedLowerBound() = max(luts, registers) is the bound with perfect packing.
// - Enables, synchronous clear and synchronous load use the LE's dedicated inputs: they cost no LUT.
#pragma once

#include <string>
#include <vector>

#include "m4k_ram.hpp"
#include "stereo/config.hpp"

namespace rtl {

struct Resources {
  long long logic_elements = 0;  // LEs, each a LUT, a register or both
  long long luts = 0;            // LEs whose LUT is used
  long long registers = 0;       // register bits outside the M4K blocks
  long long memory_bits = 0;     // bits stored in M4K blocks
  int m4k_blocks = 0;
  int multipliers = 0;           // 18 x 18 embedded multipliers

  // The LE count if Quartus packed every register-only LE with a LUT-only one.
  long long packedLowerBound() const { return luts > registers ? luts : registers; }

  Resources& operator+=(const Resources& o);
  friend Resources operator+(Resources a, const Resources& b) { return a += b; }
  friend Resources operator*(Resources a, long long n);
  bool operator==(const Resources& o) const;
  bool operator!=(const Resources& o) const { return !(*this == o); }
};

// One line of the breakdown: a block (sc_object name), how many instances it stands for, their sum.
struct BlockResources {
  std::string block;
  int instances = 1;
  Resources resources;
  bool detail = false;  // a part of the block listed before it (already inside its sum, not added again)
};

struct ResourceEstimate {
  std::vector<BlockResources> blocks;
  Resources total;  // sum of the non-detail lines
  std::vector<std::string> not_estimated;  // blocks present that have no estimate yet: missing from total
};

// The per-element formulas. n is a width in bits.
namespace cost {

// n registers with no logic: n LEs (LUT free), n registers.
Resources registerBits(long long n);
// Free-standing LUTs for decoding and control: `luts` LEs, no register (a stated allowance where noted).
Resources glue(long long luts);
// The LUTs allowed for a block's control decisions (issue, handshake, selects) where they are not counted gate by
// gate: a guess, not derived (FrameController, PrefilterXSobel).
constexpr long long kControlAllowanceLuts = 24;
// An adder or subtractor with an n-bit result on the carry chain: n LEs (the LE's arithmetic mode computes
// one sum bit and the carry), with the result registered in the same LEs when `registered`.
Resources adder(int n, bool registered);
// A counter (increment, decrement or both, with enable and load): n LEs and n registers in arithmetic mode.
Resources counter(int n);
// a < b (or <=, >=) for n-bit operands: both extended by a bit and subtracted (a + ~b for the non-strict forms),
// the sign of the difference is the answer: n LEs on the carry chain plus the LE that takes the borrow off it.
// Registered: the answer's register sits in that last LE. Against a constant Quartus often does better; n + 1
// LEs is the upper estimate.
Resources comparator(int n, bool registered = false);
// a == b for two n-bit values: ceil(n / 2) LUTs compare two bit pairs each, then an AND tree.
// Against a constant one LUT checks 4 bits.
Resources equality(int n, bool against_constant);
// LUTs to combine k signals into one (a 4-input LUT tree): ceil((k - 1) / 3).
long long lutTree(long long k);
// A `inputs`:1 multiplexer of n bits: per bit, 1 LUT for 2:1, 2 LUTs per 4:1 stage, ceil(2 (inputs - 1) / 3)
// in all; registered in the same LEs when `registered` (a 1:1 "multiplexer" is then just the register).
Resources mux(int inputs, int n, bool registered);
// |a - b| of two n-bit values: a - b on the carry chain (n + 1 LEs, the borrow is the sign), then a
// conditional two's complement of the difference by the sign (n LEs): 2 n + 1 LEs, n-bit result.
Resources absoluteDifference(int n);
// Hamming distance of two n-bit vectors: n XOR LUTs, then the popcount as an adder tree of n one-bit inputs
// (adderTree(n, 1, false)).
Resources hammingDistance(int n);
// Sum of `inputs` values of n bits each as a balanced tree of two-input adders, paired level by level
// (an odd one passes to the next level): each adder's result is as wide as the largest sum it can hold and
// costs that many LEs (adder()). Registered: the root's result, in the root adder's LEs.
Resources adderTree(int inputs, int n, bool registered);
// A depth x width memory in M4K blocks, packed by packIntoM4k (one configuration, an upper estimate).
Resources memory(int depth, int width_bits);
// One 18 x 18 embedded multiplier.
Resources multiplier();

// Bits of the slot's control part that rides along every pipeline stage after the line buffers: the flags
// work, new_column, emit, emit_from_work, out_invalid, out_sop, out_eop, and the disparity group (none when
// D / P = 1).
int slotControlBits(const stereo::PipelineConfig& config);

}  // namespace cost

}  // namespace rtl
