#include "uniqueness_checker.hpp"

namespace rtl {

UniquenessChecker::UniquenessChecker(sc_core::sc_module_name name, const stereo::PipelineConfig& config)
    : ClockedBlock(name, clk), config_(config), bm_(config.bmConfig()), delayed_(config.delayedOutput()) {}

void UniquenessChecker::tick() {
  if (reset.read()) {
    out_ = CheckedBeat{};
    checked.write(out_);
    return;
  }
  const WinnerBeat& w = winner.read();
  out_.slot = w.slot;
  if (w.slot.emit_from_work) {
    const PixelCostsBeat& pc = pixel_costs.read();
    const int d = w.disparity;
    const int last = static_cast<int>(pc.cost.size()) - 1;
    bool rejected = static_cast<long long>(pc.texture) < bm_.texture_threshold;
    if (bm_.uniqueness_ratio > 0) {
      const std::uint64_t m = w.cost;
      const std::uint64_t thresh = m + m * static_cast<std::uint64_t>(bm_.uniqueness_ratio) / 100u;
      for (int k = 0; k <= last; ++k)
        if ((k < d - 1 || k > d + 1) && pc.cost[static_cast<std::size_t>(k)] <= thresh) rejected = true;
    }
    // With delayed output (the left-right check) out_invalid belongs to the output pixel D - 1 positions back:
    // the rejection travels with this pixel in pixel_valid instead.
    if (delayed_)
      out_.slot.pixel_valid = out_.slot.pixel_valid && !rejected;
    else
      out_.slot.out_invalid = out_.slot.out_invalid || rejected;
    out_.disparity = w.disparity;
    out_.best = w.cost;
    out_.prev = d > 0 ? pc.cost[static_cast<std::size_t>(d - 1)] : 0;
    out_.next = d < last ? pc.cost[static_cast<std::size_t>(d + 1)] : 0;
  }
  checked.write(out_);
}

}  // namespace rtl

namespace rtl {

Resources UniquenessChecker::estimate() const {
  const int d = config_.sad.disparities;
  const int cost_bits = config_.costBits();
  Resources r;
  r += cost::multiplier() + cost::multiplier();  // m * ratio, then / 100 as a multiply by the reciprocal
  r += cost::adder(cost_bits + 1, false);         // thresh = m + m * ratio / 100
  r += cost::comparator(cost_bits + 1) * d;       // cost(k) <= thresh for every k
  r += cost::glue(2 * cost::lutTree(d));          // the winner +- 1 exclusion and the OR tree
  r += cost::comparator(bm_.textureSumBits());
  r += cost::mux(d, cost_bits, true) * 2;         // the costs at d - 1 and d + 1, registered
  r += cost::registerBits(cost_bits + config_.disparityBits() + cost::slotControlBits(config_));
  return r;
}

}  // namespace rtl
