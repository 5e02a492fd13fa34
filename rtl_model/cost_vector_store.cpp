#include "cost_vector_store.hpp"

#include <algorithm>

namespace rtl {

CostVectorStore::CostVectorStore(sc_core::sc_module_name name, const stereo::PipelineConfig& config)
    : ClockedBlock(name, clk),
      parallel_units_(config.parallel_units),
      delay_(static_cast<std::size_t>(config.wtaLevels())),
      delay_texture_(static_cast<std::size_t>(config.wtaLevels()), 0) {
  for (CostBeat& b : delay_) b.cost.assign(static_cast<std::size_t>(config.parallel_units), 0);
  out_.cost.assign(static_cast<std::size_t>(config.sad.disparities), 0);
}

long long CostVectorStore::registerBits(const stereo::PipelineConfig& config) const {
  const long long cost_bits = config.costBits();
  const long long texture_bits = config.bmConfig().textureSumBits();
  return static_cast<long long>(delay_.size()) * (parallel_units_ * cost_bits + texture_bits) +
         static_cast<long long>(out_.cost.size()) * cost_bits + texture_bits;
}

void CostVectorStore::tick() {
  if (reset.read()) {
    for (CostBeat& b : delay_) b.slot = Slot{};
    out_.slot = Slot{};
    pixel_costs.write(out_);
    return;
  }
  // The pixel register, from the last delay stage (or the input itself for a single unit).
  const CostBeat& in = costs.read();
  const CostBeat& last = delay_.empty() ? in : delay_.back();
  const std::uint32_t last_texture = delay_.empty() ? texture.read().texture : delay_texture_.back();
  if (last.slot.work) {
    std::copy(last.cost.begin(), last.cost.end(),
              out_.cost.begin() + static_cast<std::ptrdiff_t>(last.slot.group) * parallel_units_);
    if (last.slot.group == 0) out_.texture = last_texture;
  }
  out_.slot = last.slot;
  // The delay line, last stage first.
  for (std::size_t l = delay_.size(); l-- > 1;) {
    delay_[l] = delay_[l - 1];
    delay_texture_[l] = delay_texture_[l - 1];
  }
  if (!delay_.empty()) {
    delay_[0] = in;
    delay_texture_[0] = texture.read().texture;
  }
  pixel_costs.write(out_);
}

}  // namespace rtl

namespace rtl {

// Registers only: the group's P costs load the pixel register with an enable per group (no multiplexers).
Resources CostVectorStore::estimate(const stereo::PipelineConfig& config) const {
  return cost::registerBits(registerBits(config) +
                            static_cast<long long>(delay_.size() + 1) * cost::slotControlBits(config));
}

}  // namespace rtl
