#include "window_registers.hpp"

#include <algorithm>
#include <initializer_list>

namespace rtl {

WindowRegisters::WindowRegisters(sc_core::sc_module_name name, const stereo::PipelineConfig& config)
    : sc_module(name),
      window_(config.sad.window),
      depth_(config.sad.disparities),
      left_(kColumnLanes, 0),
      right_(static_cast<std::size_t>(kColumnLanes) * 2 * depth_, 0) {}

void WindowRegisters::shift(const std::uint8_t* left_column, const std::uint8_t* right_column) {
  std::copy(left_column, left_column + kColumnLanes, left_.begin());
  head_ = head_ + 1 == depth_ ? 0 : head_ + 1;
  for (const int slot : {head_, head_ + depth_})
    std::copy(right_column, right_column + kColumnLanes, right_.begin() + static_cast<std::ptrdiff_t>(slot) * kColumnLanes);
}

void WindowRegisters::clear() {
  std::fill(left_.begin(), left_.end(), 0);
  std::fill(right_.begin(), right_.end(), 0);
  head_ = 0;
}

}  // namespace rtl
