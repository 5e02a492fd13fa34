#include "sad_unit.hpp"

namespace rtl {

SadUnit::SadUnit(sc_core::sc_module_name name, const stereo::PipelineConfig& config, int index)
    : SadUnit(name, config, index, MatchingCost::of(config)) {}

// index (u) places the unit in SadArray's register arrays (attachRegisters); the unit itself does not need it.
SadUnit::SadUnit(sc_core::sc_module_name name, const stereo::PipelineConfig& config, int /*index*/, MatchingCost cost)
    : sc_module(name), config_(config), cost_(cost) {}

long long SadUnit::registerBits(const stereo::PipelineConfig& config) const {
  // The column-cost register and, per group, the window sum (costBits) and the w column costs it has summed
  // (columnCostBits each).
  const long long per_group = config.costBits() + static_cast<long long>(config.sad.window) * config.columnCostBits();
  return config.columnCostBits() + config.sweeps() * per_group;
}

namespace {

// The G:1 select of n right-vector bits and the XOR of each with the left bit, as LUTs (cost::mux's select: a 2:1
// in one LUT, a 4:1 in two, larger ones a tree of those). Without a select the XOR is a LUT of its own. When the
// select's last stage is a 2:1 (G = 2, 8, 32, any G not a power of 4) its LUT has three inputs and takes the left
// bit as its fourth: the XOR is free. When it is a 4:1 (G = 4, 16, 64) the two-LUT form uses all eight inputs;
// behind the XOR the mapper builds that stage instead as the candidates gated by their decoded group in three
// LUTs, ORed and XORed with the left bit in a fourth: two LUTs a bit more than the select alone (the netlist at
// G = 4: four LUTs a bit; at G = 2 one, at G = 8 five, as the select alone).
Resources censusSelectAndXor(int groups, int n) {
  if (groups == 1) return cost::glue(n);
  int last_stage = groups;
  while (last_stage > 4 && last_stage % 4 == 0) last_stage /= 4;
  const bool xor_folds = last_stage != 4;
  return cost::mux(groups, n, false) + cost::glue(xor_folds ? 0 : 2LL * n);
}

}  // namespace

Resources SadUnit::estimate() const {
  const int groups = config_.sweeps();
  const int w = config_.sad.window;
  const int cost_bits = config_.costBits();
  const int pixel_bits = stereo::PipelineConfig::bitsFor(config_.maxPixel());  // 8, fewer when prefiltered
  Resources r;
  if (cost_.census) {
    // The right column's select (w vectors) and w Hamming lanes: per bit the XOR of the left bit with the
    // selected right bit, then each lane's popcount tree; the adder tree of the w counts.
    const int bits = cost_.elementBits();
    r += censusSelectAndXor(groups, bits * w);
    r += cost::adderTree(bits, 1, false) * w;
    r += cost::adderTree(w, stereo::PipelineConfig::bitsFor(static_cast<std::uint32_t>(bits)), true);
  } else {
    // With D / P groups the unit reads right column x - (g P + u): a G:1 select of w pixels (none when G = 1).
    r += cost::mux(groups, pixel_bits * w, false);
    // Stage 2: w absolute differences and their adder tree into the column-cost register.
    r += cost::absoluteDifference(pixel_bits) * w;
    r += cost::adderTree(w, pixel_bits, true);
  }
  // Stage 3: S + C(x) - C(x - w) into the window-sum register.
  r += cost::adder(cost_bits, false) + cost::adder(cost_bits, true);
  // The rest of the state: groups are served in turn, so all groups' window sums and column-cost histories
  // form one shift chain that advances with each work slot, its output always the current group's oldest
  // word: no read multiplexers, one register-only LE per bit.
  const long long packed = config_.columnCostBits() + cost_bits;  // the two registers counted above
  r += cost::registerBits(registerBits(config_) - packed);
  return r;
}

void SadUnit::trace(sc_core::sc_trace_file* tf) const {
  const std::string p = name();
  if (column_cost_ == nullptr) return;  // not attached to a SadArray: no registers to show
  sc_core::sc_trace(tf, *column_cost_, p + ".column_cost");
  sc_core::sc_trace(tf, *window_sum_group0_, p + ".window_sum_g0");
}

}  // namespace rtl
