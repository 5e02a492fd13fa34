#include "window_registers.hpp"

#include <algorithm>
#include <initializer_list>

namespace rtl {

WindowRegisters::WindowRegisters(sc_core::sc_module_name name, const stereo::PipelineConfig& config)
    : WindowRegisters(name, config, MatchingCost::of(config)) {}

WindowRegisters::WindowRegisters(sc_core::sc_module_name name, const stereo::PipelineConfig& config,
                                 MatchingCost cost)
    : sc_module(name),
      window_(config.sad.window),
      depth_(config.sad.disparities),
      element_bits_(cost.elementBits()),
      stride_(window_ <= kNarrowLanes ? kNarrowLanes : kColumnLanes),
      left_(cost.census ? 0 : kColumnLanes, 0),
      right_(cost.census ? 0 : static_cast<std::size_t>(stride_) * 2 * depth_, 0),
      left_census_(cost.census ? static_cast<std::size_t>(window_) : 0),
      right_census_(cost.census ? static_cast<std::size_t>(window_) * 2 * depth_ : 0) {}

void WindowRegisters::shiftCensus(const CensusVector* left_column, const CensusVector* right_column) {
  std::copy(left_column, left_column + window_, left_census_.begin());
  head_ = head_ + 1 == depth_ ? 0 : head_ + 1;
  for (const int slot : {head_, head_ + depth_})
    std::copy(right_column, right_column + window_,
              right_census_.begin() + static_cast<std::ptrdiff_t>(slot) * window_);
}

void WindowRegisters::shift(const std::uint8_t* left_column, const std::uint8_t* right_column) {
  // The lanes beyond stride_ lie beyond the window: 0 on the bus, and never read.
  std::copy(left_column, left_column + kColumnLanes, left_.begin());
  head_ = head_ + 1 == depth_ ? 0 : head_ + 1;
  for (const int slot : {head_, head_ + depth_})
    std::copy(right_column, right_column + stride_, right_.begin() + static_cast<std::ptrdiff_t>(slot) * stride_);
}

void WindowRegisters::clear() {
  std::fill(left_.begin(), left_.end(), 0);
  std::fill(right_.begin(), right_.end(), 0);
  std::fill(left_census_.begin(), left_census_.end(), CensusVector{});
  std::fill(right_census_.begin(), right_census_.end(), CensusVector{});
  head_ = 0;
}

}  // namespace rtl
