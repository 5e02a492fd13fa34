#include "sad_unit.hpp"

#include <algorithm>

namespace rtl {

SadUnit::SadUnit(sc_core::sc_module_name name, const stereo::PipelineConfig& config, int index)
    : sc_module(name),
      index_(index),
      window_(config.sad.window),
      cost_mask_(config.costBits() >= 32 ? 0xFFFFFFFFu : ((1u << config.costBits()) - 1u)),
      stride_(config.sad.window + 1),
      state_(static_cast<std::size_t>(config.sweeps()) * (config.sad.window + 1), 0) {}

void SadUnit::clear() {
  column_cost_ = 0;
  std::fill(state_.begin(), state_.end(), 0);
}

long long SadUnit::registerBits(const stereo::PipelineConfig& config) const {
  return config.columnCostBits() + static_cast<long long>(config.sweeps()) * (config.sad.window + 1) * config.costBits();
}

void SadUnit::trace(sc_core::sc_trace_file* tf) const {
  const std::string p = name();
  sc_core::sc_trace(tf, column_cost_, p + ".column_cost");
  sc_core::sc_trace(tf, state_[0], p + ".window_sum_g0");
}

}  // namespace rtl
