#include "sgm_aggregation.hpp"

#include <algorithm>

#include "stereo/errors.hpp"

namespace rtl {

namespace {

// One path's L_r added into the sums, d by d. The two arrays never overlap (a path register, the S register):
// said so, the compiler vectorises the loop, and builds it twice, for AVX2 and any x86-64, chosen when the
// program loads.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
[[gnu::target_clones("avx2", "default")]]
#endif
void addPathCosts(const std::uint32_t* __restrict l, int n, std::uint32_t* __restrict sum) {
  for (int d = 0; d < n; ++d) sum[d] += l[d];
}

}  // namespace

SgmAggregation::SgmAggregation(sc_core::sc_module_name name, const stereo::PipelineConfig& config)
    : ClockedBlock(name, clk),
      config_(config),
      disparities_(config.sad.disparities),
      parallel_units_(config.parallel_units),
      groups_(config.sweeps()),
      collect_(static_cast<std::size_t>(config.sad.disparities), 0),
      sum_(static_cast<std::size_t>(config.sad.disparities), 0),
      delay_(static_cast<std::size_t>(config.sweeps() + 2)) {
  if (!config.sad.sgm()) throw stereo::ConfigError("SgmAggregation: the configuration has no SGM aggregation");
  units_.reserve(stereo::sgm_path::kCount);
  for (int i = 0; i < stereo::sgm_path::kCount; ++i)
    if (config.sad.sgmPath(stereo::sgm_path::kOrder[i])) units_.emplace_back(config, i);
  out_.cost.assign(static_cast<std::size_t>(config.parallel_units), 0);
}

void SgmAggregation::clear() {
  for (SgmPathUnit& u : units_) u.clear();
  collected_ = pathed_ = Slot{};
  for (Slot& s : delay_) s = Slot{};
  delay_head_ = 0;
  out_.slot = Slot{};
}

void SgmAggregation::tick() {
  if (reset.read()) {
    clear();
    aggregated.write(out_);
    return;
  }
  const CostBeat& in = costs.read();
  // Output register: the slot D / P + 2 edges old, with its group's sums (S holds its pixel's: see the header).
  const Slot& leaving = delay_[static_cast<std::size_t>(delay_head_)];
  out_.slot = leaving;
  if (leaving.work)
    std::copy_n(sum_.begin() + static_cast<std::ptrdiff_t>(leaving.group) * parallel_units_, parallel_units_,
                out_.cost.begin());
  delay_[static_cast<std::size_t>(delay_head_)] = in.slot;
  delay_head_ = delay_head_ + 1 == static_cast<int>(delay_.size()) ? 0 : delay_head_ + 1;

  // Stage 2: the sums of the paths' L registers; the paths store L_r(p), M_r(p).
  if (pathed_.work) {
    const std::uint32_t* first = units_[0].costs();
    std::copy(first, first + disparities_, sum_.begin());
    for (std::size_t i = 1; i < units_.size(); ++i) addPathCosts(units_[i].costs(), disparities_, sum_.data());
    for (SgmPathUnit& u : units_) u.storePath(pathed_.sgm_centre);
  }
  // Stage 1: the path cells, on the complete collect register.
  if (collected_.work)
    for (SgmPathUnit& u : units_) u.loadPath(collect_.data(), (collected_.sgm_region >> u.path()) & 1u);
  pathed_ = collected_;

  // Stage 0: the group's costs into the collect register; the pixel is complete at its last group, when the row
  // paths read column xc + 1 (0 after the last column).
  collected_.work = false;
  if (in.slot.work) {
    std::copy(in.cost.begin(), in.cost.end(),
              collect_.begin() + static_cast<std::ptrdiff_t>(in.slot.group) * parallel_units_);
    if (in.slot.group == groups_ - 1) {
      collected_ = in.slot;
      const int next = (in.slot.sgm_region & kSgmCentreLastColumn) != 0u ? 0 : in.slot.sgm_centre + 1;
      for (SgmPathUnit& u : units_) u.readAhead(next);
    }
  }
  aggregated.write(out_);
}

long long SgmAggregation::registerBits() const {
  const long long control = cost::slotControlBits(config_);
  long long bits = static_cast<long long>(disparities_) * config_.costBits() +
                   static_cast<long long>(disparities_) * config_.aggregatedCostBits() +
                   static_cast<long long>(parallel_units_) * config_.aggregatedCostBits() +
                   static_cast<long long>(delay_.size() + 2) * control;
  for (const SgmPathUnit& u : units_) bits += u.registerBits();
  return bits;
}

MemoryFootprint SgmAggregation::footprint() const {
  MemoryFootprint f;
  for (const SgmPathUnit& u : units_) f += u.footprint();
  return f;
}

Resources SgmAggregation::estimateOwn() const {
  using namespace cost;
  const int control = slotControlBits(config_);
  const int column_bits = config_.columnBits();
  Resources r;
  // The collect register (loaded group by group with an enable: no mux) and the two stage registers' pixel
  // fields (control bits, the centre column, the region bits).
  r += cost::registerBits(static_cast<long long>(disparities_) * config_.costBits());
  r += cost::registerBits(2LL * (control + column_bits + stereo::sgm_path::kCount + 2));
  // S: per d an adder tree of the paths' L, registered.
  r += adderTree(static_cast<int>(units_.size()), config_.sgmPathBits(), true) * disparities_;
  // The serialiser: the output register takes one of D / P groups of P sums (a registered select).
  r += mux(groups_, parallel_units_ * config_.aggregatedCostBits(), true);
  // The slot-control delay line beside the datapath.
  r += cost::registerBits(static_cast<long long>(delay_.size()) * control);
  // The row memories' read address xc + 1 (0 after the last column), shared by every row path; the M4K registers it.
  if (std::any_of(units_.begin(), units_.end(), [](const SgmPathUnit& u) { return u.rowPath(); }))
    r += adder(column_bits, false);
  return r;
}

Resources SgmAggregation::estimate() const {
  Resources r = estimateOwn();
  for (const SgmPathUnit& u : units_) r += u.estimate();
  return r;
}

void SgmAggregation::trace(sc_core::sc_trace_file* tf) const {
  const std::string p = name();
  sc_trace(tf, out_, p + ".aggregated");
  sc_trace(tf, collected_, p + ".collected");
  sc_trace(tf, pathed_, p + ".pathed");
}

}  // namespace rtl
