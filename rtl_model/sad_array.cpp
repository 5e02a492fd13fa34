#include "sad_array.hpp"

#include <algorithm>

#include "column_costs.hpp"
#include "window_sum.hpp"

namespace rtl {

SadArray::SadArray(sc_core::sc_module_name name, const stereo::PipelineConfig& config)
    : SadArray(name, config, MatchingCost::of(config)) {}

SadArray::SadArray(sc_core::sc_module_name name, const stereo::PipelineConfig& config, MatchingCost cost)
    : ClockedBlock(name, clk),
      window("window", config, cost),
      units("unit", static_cast<std::size_t>(config.parallel_units),
            [&config, cost](const char* unit_name, std::size_t i) {
              return new SadUnit(unit_name, config, static_cast<int>(i), cost);  // sc_vector owns its elements
            }),
      config_(config),
      cost_(cost),
      parallel_units_(config.parallel_units),
      lanes_(config.sad.window <= kNarrowLanes ? kNarrowLanes : kColumnLanes),
      cost_mask_(config.costBits() >= 32 ? 0xFFFFFFFFu : ((1u << config.costBits()) - 1u)),
      history_address_(static_cast<std::size_t>(config.sweeps()), 0),
      column_cost_(static_cast<std::size_t>(config.parallel_units), 0),
      state_(static_cast<std::size_t>(config.sweeps()) * (config.sad.window + 1) * config.parallel_units, 0) {
  out_.cost.assign(static_cast<std::size_t>(config.parallel_units), 0);
  for (std::size_t u = 0; u < units.size(); ++u) units[u].attachRegisters(&column_cost_[u], &state_[u]);
}

long long SadArray::registerBits() const {
  long long bits = window.registerBits();
  for (const SadUnit& u : units) bits += u.registerBits(config_);
  return bits;
}

Resources SadArray::estimate() const {
  Resources r = window.estimate() + cost::registerBits(3LL * cost::slotControlBits(config_));
  for (const SadUnit& u : units) r += u.estimate();
  return r;
}

void SadArray::trace(sc_core::sc_trace_file* tf) const {
  for (const SadUnit& u : units) u.trace(tf);
}

void SadArray::clear() {
  window.clear();
  std::fill(history_address_.begin(), history_address_.end(), 0);
  std::fill(column_cost_.begin(), column_cost_.end(), 0);
  std::fill(state_.begin(), state_.end(), 0);
  stage1_slot_ = stage2_slot_ = Slot{};
  out_.slot = Slot{};
}

void SadArray::computeColumnCosts(int first_disparity) {
  // Consecutive disparities' right columns lie window.stride() bytes apart, falling (WindowRegisters::rightColumn).
  columnCosts(window.leftColumn(), window.rightColumn(first_disparity), window.stride(), lanes_, parallel_units_,
              column_cost_.data());
}

namespace {

// The window-sum stage of p units: slideWindowSum (window_sum.hpp) for each, and S goes to the output register.
// The four arrays never overlap. Built twice (AVX2 and baseline x86-64, chosen when the program loads) where the
// compiler supports it: the loop is the array's per-unit work.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
[[gnu::target_clones("avx2", "default")]]
#endif
void accumulateUnits(std::uint32_t* __restrict sum, std::uint32_t* __restrict oldest,
                     const std::uint32_t* __restrict column, std::uint32_t* __restrict cost, std::size_t p,
                     std::uint32_t mask) {
  for (std::size_t u = 0; u < p; ++u) {
    const std::uint32_t s = slideWindowSum(sum[u], oldest[u], column[u], mask);
    sum[u] = s;
    cost[u] = s;
  }
}

}  // namespace

void SadArray::accumulate(int group) {
  // Every unit of the group: S = S + C(x) - C(x - w), and C(x) replaces C(x - w) in the history ring.
  const std::size_t p = static_cast<std::size_t>(parallel_units_);
  int& address = history_address_[static_cast<std::size_t>(group)];
  std::uint32_t* sum = &state_[static_cast<std::size_t>(group) * (config_.sad.window + 1) * p];
  std::uint32_t* oldest = sum + (1 + static_cast<std::size_t>(address)) * p;
  accumulateUnits(sum, oldest, column_cost_.data(), out_.cost.data(), p, cost_mask_);
  address = address + 1 == config_.sad.window ? 0 : address + 1;
}

namespace {

// The census column costs of p units: unit u's sum over the w rows of popcount(left ^ right), its right column
// w vectors below unit u - 1's (WindowRegisters::rightCensus: disparities d and d + 1 lie one column apart, falling).
// Rows is w where it is known when compiling (the common census windows), 0 for any w: with the row loop unrolled
// the left column stays in registers and no loop test runs per row. Wide is false when the census vectors have at
// most 64 bits (c <= 7), so every high word is zero and only the low words are counted.
template <int Rows, bool Wide>
[[gnu::always_inline]] inline void hammingColumnCostsOf(const CensusVector* __restrict left,
                                                         const CensusVector* first_right, int w, int p,
                                                         std::uint32_t* __restrict out) {
  const int rows = Rows > 0 ? Rows : w;
  for (int u = 0; u < p; ++u) {
    const CensusVector* right = first_right - static_cast<std::ptrdiff_t>(u) * rows;
    std::uint32_t sum = 0;
    for (int i = 0; i < rows; ++i) {
      sum += static_cast<std::uint32_t>(__builtin_popcountll(left[i].lo ^ right[i].lo));
      if constexpr (Wide) sum += static_cast<std::uint32_t>(__builtin_popcountll(left[i].hi ^ right[i].hi));
    }
    out[u] = sum;
  }
}

template <bool Wide>
[[gnu::always_inline]] inline void hammingColumnCostsFor(const CensusVector* __restrict left, const CensusVector* first_right, int w, int p,
                           std::uint32_t* __restrict out) {
  switch (w) {
    case 1: hammingColumnCostsOf<1, Wide>(left, first_right, w, p, out); return;
    case 3: hammingColumnCostsOf<3, Wide>(left, first_right, w, p, out); return;
    case 5: hammingColumnCostsOf<5, Wide>(left, first_right, w, p, out); return;
    case 7: hammingColumnCostsOf<7, Wide>(left, first_right, w, p, out); return;
    case 9: hammingColumnCostsOf<9, Wide>(left, first_right, w, p, out); return;
    default: hammingColumnCostsOf<0, Wide>(left, first_right, w, p, out); return;
  }
}

// Built twice where the compiler supports it, for CPUs with the POPCNT instruction and for any x86-64, chosen when
// the program loads: without it each 64-bit popcount is a libgcc call, which took a quarter of a census run's
// samples in a profile. The result is the same.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
[[gnu::target_clones("popcnt", "default")]]
#endif
void hammingColumnCosts(const CensusVector* __restrict left, const CensusVector* first_right, int w, int p,
                        bool wide, std::uint32_t* __restrict out) {
  if (wide)
    hammingColumnCostsFor<true>(left, first_right, w, p, out);
  else
    hammingColumnCostsFor<false>(left, first_right, w, p, out);
}

}  // namespace

void SadArray::computeHammingColumnCosts(int first_disparity) {
  // Each unit: the sum over the w rows of popcount(left vector ^ right vector) (stream.hpp's hammingDistance).
  hammingColumnCosts(window.leftCensus(), window.rightCensus(first_disparity), config_.sad.window, parallel_units_,
                     config_.censusBits() > 64, column_cost_.data());
}

void SadArray::tickCensus() {
  if (reset.read()) {
    clear();
    costs.write(out_);
    return;
  }
  // The same three stages as tick(), on census columns.
  out_.slot = stage2_slot_;
  if (stage2_slot_.work) accumulate(stage2_slot_.group);
  if (stage1_slot_.work) computeHammingColumnCosts(stage1_slot_.group * parallel_units_);
  stage2_slot_ = stage1_slot_;
  const CensusColumnBeat& left = left_census->read();
  if (left.slot.new_column) window.shiftCensus(left.v.data(), right_census->read().v.data());
  stage1_slot_ = left.slot;
  costs.write(out_);
}

void SadArray::tick() {
  if (cost_.census) {
    tickCensus();
    return;
  }
  if (reset.read()) {
    clear();
    costs.write(out_);
    return;
  }
  // Stage 3: window sums from the column costs registered at the previous edge.
  out_.slot = stage2_slot_;
  if (stage2_slot_.work) accumulate(stage2_slot_.group);
  // Stage 2: column costs from the window registers loaded at the previous edge.
  if (stage1_slot_.work) computeColumnCosts(stage1_slot_.group * parallel_units_);
  stage2_slot_ = stage1_slot_;
  // Stage 1: window registers.
  const ColumnBeat& left = left_column.read();
  if (left.slot.new_column) window.shift(left.px.data(), right_column.read().px.data());
  stage1_slot_ = left.slot;
  costs.write(out_);
}

}  // namespace rtl
