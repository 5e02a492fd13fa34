#include "sad_array.hpp"

namespace rtl {

SadArray::SadArray(sc_core::sc_module_name name, const stereo::PipelineConfig& config)
    : sc_module(name),
      window("window", config),
      units("unit", static_cast<std::size_t>(config.parallel_units),
            [&config](const char* unit_name, std::size_t i) {
              return new SadUnit(unit_name, config, static_cast<int>(i));  // sc_vector owns its elements
            }),
      config_(config) {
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

void SadArray::trace(sc_core::sc_trace_file* tf) const {
  for (const SadUnit& u : units) u.trace(tf);
}

void SadArray::tick() {
  const std::size_t p = units.size();
  if (reset.read()) {
    for (SadUnit& u : units) u.clear();
    window.clear();
    stage1_slot_ = stage2_slot_ = Slot{};
    out_.slot = Slot{};
    costs.write(out_);
    return;
  }
  // Stage 3: window sums from the column costs registered at the previous edge.
  out_.slot = stage2_slot_;
  if (stage2_slot_.work)
    for (std::size_t u = 0; u < p; ++u) out_.cost[u] = units[u].accumulate(stage2_slot_.group);
  // Stage 2: column costs from the window registers loaded at the previous edge.
  if (stage1_slot_.work) {
    const int base = stage1_slot_.group * static_cast<int>(p);
    for (std::size_t u = 0; u < p; ++u) units[u].computeColumnCost(window, base + static_cast<int>(u));
  }
  stage2_slot_ = stage1_slot_;
  // Stage 1: window registers.
  const ColumnBeat& left = left_column.read();
  if (left.slot.new_column) window.shift(left.px.data(), right_column.read().px.data());
  stage1_slot_ = left.slot;
  costs.write(out_);
}

}  // namespace rtl
