#include "sad_array.hpp"

#include <algorithm>

namespace rtl {

SadArray::SadArray(sc_core::sc_module_name name, const stereo::PipelineConfig& config)
    : sc_module(name),
      window("window", config),
      units("unit", static_cast<std::size_t>(config.parallel_units),
            [&config](const char* unit_name, std::size_t i) {
              return new SadUnit(unit_name, config, static_cast<int>(i));  // sc_vector owns its elements
            }),
      config_(config),
      history_address_(static_cast<std::size_t>(config.sweeps()), 0) {
  for (SadUnit& u : units) unit_.push_back(&u);
  out_.cost.assign(static_cast<std::size_t>(config.parallel_units), 0);
  SC_HAS_PROCESS(SadArray);
  SC_METHOD(tick);
  sensitive << clk.pos();
  dont_initialize();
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

void SadArray::tick() {
  const std::size_t p = units.size();
  if (reset.read()) {
    for (SadUnit& u : units) u.clear();
    window.clear();
    std::fill(history_address_.begin(), history_address_.end(), 0);
    stage1_slot_ = stage2_slot_ = Slot{};
    out_.slot = Slot{};
    costs.write(out_);
    return;
  }
  // Stage 3: window sums from the column costs registered at the previous edge.
  out_.slot = stage2_slot_;
  if (stage2_slot_.work) {
    int& address = history_address_[stage2_slot_.group];
    std::uint32_t* cost = out_.cost.data();
    for (std::size_t u = 0; u < p; ++u) cost[u] = unit_[u]->accumulate(stage2_slot_.group, address);
    address = address + 1 == config_.sad.window ? 0 : address + 1;
  }
  // Stage 2: column costs from the window registers loaded at the previous edge.
  if (stage1_slot_.work) {
    const int base = stage1_slot_.group * static_cast<int>(p);
    for (std::size_t u = 0; u < p; ++u) unit_[u]->computeColumnCost(window, base + static_cast<int>(u));
  }
  stage2_slot_ = stage1_slot_;
  // Stage 1: window registers.
  const ColumnBeat& left = left_column.read();
  if (left.slot.new_column) window.shift(left.px.data(), right_column.read().px.data());
  stage1_slot_ = left.slot;
  costs.write(out_);
}

}  // namespace rtl
