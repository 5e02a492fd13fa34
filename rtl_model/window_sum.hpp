// The window sum of the incremental column-sum form, written once for the two blocks that keep one: SadArray's
// units (the SAD or Hamming window cost of each disparity) and TextureAccumulator (OpenCV mode's texture).
//   S(x) = S(x - 1) + C(x) - C(x - w), wrapping at the register's width (mask),
// with C(x) replacing C(x - w) in the history of the last w column values. After w columns S is the sum of the
// last w column values whatever the registers held before, so no per-row restart is needed.
// On the FPGA: an adder and a subtractor of the register's width, the sum register, and a w-deep ring (or shift
// register) of column values; each block counts them in its own estimate().
#pragma once

#include <cstdint>

namespace rtl {

// One step: returns S(x) from S(x - 1) = sum, C(x) = column and C(x - w) = oldest, and overwrites oldest with
// C(x) (the ring entry that C(x - w) leaves).
inline std::uint32_t slideWindowSum(std::uint32_t sum, std::uint32_t& oldest, std::uint32_t column,
                                    std::uint32_t mask) {
  const std::uint32_t next = (sum + column - oldest) & mask;
  oldest = column;
  return next;
}

}  // namespace rtl
