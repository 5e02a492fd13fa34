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

Resources SadUnit::estimate() const {
  const int groups = config_.sweeps();
  const int w = config_.sad.window;
  const int cost_bits = config_.costBits();
  const int pixel_bits = stereo::PipelineConfig::bitsFor(config_.maxPixel());  // 8, fewer when prefiltered
  Resources r;
  if (cost_.census) {
    // The right column's select (w vectors), w Hamming lanes and the adder tree of their counts.
    const int bits = cost_.elementBits();
    r += cost::mux(groups, bits * w, false);
    r += cost::hammingDistance(bits) * w;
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
