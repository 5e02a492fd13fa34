// Counts of a Yosys JSON netlist produced by hdl/synth/cyclone_le.ys: per module (hierarchy kept) the Cyclone II
// logic elements it maps to, its flip-flops, block-RAM bits and multipliers, how its flip-flops pack into the LEs
// of the logic feeding them, and its deepest register-to-register path.
//
// Cell kinds the flow leaves (anything else is listed in ModuleStats::unmapped):
//   $lut               one LE in normal mode (a 4-input LUT), unless it is absorbed into an arithmetic LE: the
//                      arithmetic LE's LUT halves are 3-input functions of its two data inputs and the carry-in,
//                      so a LUT that only feeds one operand of one adder bit (fanout 1) and, with the other operand,
//                      depends on at most two signals costs nothing (a conditional complement (d ^ s) + s, an
//                      inverted operand)
//   cyc_le_arith       one LE in arithmetic mode (sum and carry of one adder bit, on the carry chain)
//   cyc_le_carry_out   one LE that takes a carry off the chain
//   $_*DFF*_ etc.      one flip-flop each (enable, synchronous and asynchronous clear are the LE register's inputs)
//   $mem / $mem_v2     a memory of SIZE x WIDTH bits, packed into M4K blocks by rtl::packIntoM4k
//   cyc_mult18         ceil(A / 18) x ceil(B / 18) embedded 18 x 18 multipliers
//   a module's name    an instance of another module of the netlist
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace synth {

// Delays of the Fmax estimate, in ns. Assumed round figures of the order of a Cyclone II -6 speed grade (LUT
// about 0.4 ns, a carry hop under 0.1 ns, general routing the larger part of each level), not a timing model.
struct DelayModel {
  double clock_to_out = 0.3;  // register clock-to-output
  double setup = 0.1;         // register set-up
  double lut = 0.45;          // a LUT, or an arithmetic LE from its data inputs (to sum or carry)
  double routing = 0.55;      // general routing between two LEs (none along the carry chain)
  double carry = 0.08;        // carry-in to carry-out of an arithmetic LE
  double carry_to_sum = 0.3;  // carry-in to the sum output (through the LUT's sum half)
};

struct Path {
  double ns = 0.0;     // register (or module input) to register (or module output), without clock-to-out/set-up
  int les = 0;         // LEs along it
  int carry_hops = 0;  // of those, the ones entered on the carry chain
};

struct Counts {
  long long lut_les = 0;      // $lut, less the absorbed ones
  long long absorbed_luts = 0;  // $lut folded into the arithmetic LE they feed (not in lut_les)
  long long arith_les = 0;    // cyc_le_arith + cyc_le_carry_out
  long long carry_out_les = 0;  // of arith_les, the cyc_le_carry_out
  long long flip_flops = 0;
  long long packed_flip_flops = 0;  // flip-flops that sit in the LE of the LUT or arithmetic LE feeding them
  long long memory_bits = 0;
  long long m4k_blocks = 0;
  long long multipliers = 0;

  long long logicLes() const { return lut_les + arith_les; }
  // Every LE of logic, plus one LE for each flip-flop with no LUT of its own to sit behind (the upper end).
  long long logicElements() const { return logicLes() + flip_flops - packed_flip_flops; }
  // Perfect packing (Quartus packing every lone register with an unrelated LUT): the lower end.
  long long logicElementsPacked() const { return logicLes() > flip_flops ? logicLes() : flip_flops; }
  // No packing at all: every flip-flop in its own LE (for reference).
  long long logicElementsUnpacked() const { return logicLes() + flip_flops; }
  Counts& operator+=(const Counts& o);
};

struct ModuleStats {
  std::string name;       // the netlist's module name (with Yosys' $paramod prefix)
  std::string base_name;  // the HDL module it derives from
  Counts own;             // cells of this module alone
  Path deepest;           // within this module; instance outputs and inputs count as registered
  std::map<std::string, int> instances;  // child module name -> how many
  std::vector<std::string> unmapped;     // cell types the counts do not know (each once)
};

class Netlist {
 public:
  // Parses a Yosys write_json netlist; throws stereo::InputError when it is not one or `top` is missing.
  Netlist(const nlohmann::json& netlist, const std::string& top, const DelayModel& delays = DelayModel{});

  const std::string& top() const { return top_; }
  const std::map<std::string, ModuleStats>& modules() const { return modules_; }
  // Counts of the module with everything instantiated below it.
  Counts inclusive(const std::string& module) const;
  // How many times each module occurs in the hierarchy under top (top: 1).
  std::map<std::string, long long> occurrences() const;
  // Cell types not counted anywhere in the hierarchy.
  std::vector<std::string> unmapped() const;

  // The HDL module a Yosys module name derives from: "$paramod\sad_unit\INDEX=..." -> "sad_unit",
  // "$paramod$3f2a...\wta_tree" -> "wta_tree", "stereo_top" -> "stereo_top".
  static std::string baseName(const std::string& yosys_name);

 private:
  std::string top_;
  std::map<std::string, ModuleStats> modules_;
};

}  // namespace synth
