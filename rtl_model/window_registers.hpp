// WindowRegisters: the image columns the SAD units read. On the FPGA: a w-pixel register for the current left
// column and a shift register of the last D right columns (right column x - d feeds the units for disparity d).
// Loaded by SadArray's clocked process when a slot brings a new column; no process of its own.
// Cost: 8 w (D + 1) register bits; the right-column shift register is a ring here (same contents, O(1) shift),
// stored twice over so that consecutive disparities read consecutive slots.
// Columns are stored stride() bytes apart: the lanes that can hold the window (kNarrowLanes for w <= 16, else
// kColumnLanes), the lanes beyond the window at 0, as the column bus carries them.
// Census cost (MatchingCost::census): the columns are w census vectors instead (shiftCensus, leftCensus,
// rightCensus; stored w wide), (c^2 - 1) w (D + 1) register bits; the pixel arrays stay empty.
#pragma once

#include <cstdint>
#include <vector>

#include <systemc>

#include "matching_cost.hpp"
#include "resources.hpp"
#include "stereo/config.hpp"
#include "stream.hpp"

namespace rtl {

class WindowRegisters : public sc_core::sc_module {
 public:
  WindowRegisters(sc_core::sc_module_name name, const stereo::PipelineConfig& config);
  WindowRegisters(sc_core::sc_module_name name, const stereo::PipelineConfig& config, MatchingCost cost);

  // Clock edge with a new column: left column replaces the register, right column enters the shift register.
  void shift(const std::uint8_t* left_column, const std::uint8_t* right_column);
  void clear();

  const std::uint8_t* leftColumn() const { return left_.data(); }
  // The right column d positions back (d = 0: the column that arrived with the current left column), 0 <= d < D.
  // The ring is stored twice over (slot s and s + D hold the same column), so columns d, d + 1, ... lie at falling
  // addresses without a wrap.
  // Consecutive disparities' columns lie stride() bytes apart (falling addresses).
  const std::uint8_t* rightColumn(int d) const {
    return &right_[static_cast<std::size_t>(head_ + depth_ - d) * static_cast<std::size_t>(stride_)];
  }
  int stride() const { return stride_; }
  // Census cost: the same shift register of vector columns (w vectors each, oldest row first).
  void shiftCensus(const CensusVector* left_column, const CensusVector* right_column);
  const CensusVector* leftCensus() const { return left_census_.data(); }
  const CensusVector* rightCensus(int d) const {
    return &right_census_[static_cast<std::size_t>(head_ + depth_ - d) * window_];
  }
  int window() const { return window_; }
  long long registerBits() const { return static_cast<long long>(element_bits_) * window_ * (depth_ + 1); }
  // Estimated cost on a Cyclone II: registers only (the shift enable is the LE's clock enable).
  Resources estimate() const { return cost::registerBits(registerBits()); }

 private:
  int window_;
  int depth_;
  int element_bits_;
  int stride_;  // bytes per stored pixel column: kNarrowLanes or kColumnLanes
  int head_ = 0;
  std::vector<std::uint8_t> left_;
  std::vector<std::uint8_t> right_;
  std::vector<CensusVector> left_census_;
  std::vector<CensusVector> right_census_;
};

}  // namespace rtl
