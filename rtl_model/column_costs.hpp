// The SAD array's column costs (SadArray's stage 2): for each of `units` consecutive disparities, the sum over a
// column's lanes of |L - R|, the left column against that disparity's right column. The right columns lie
// `stride` bytes apart, falling: unit u's is right - u * stride (WindowRegisters' layout). Lanes beyond the window
// are 0 on both sides, so they add nothing.
//
// The work of every SAD unit at every cycle, so it is done as the CPU allows, each way giving the same sums:
//   kBest    AVX2 eight units at a time where the CPU has it (chosen once at run time), then SSE2 four at a time,
//            then one at a time;
//   kSse2    as kBest without AVX2 (the way on an x86-64 CPU without it);
//   kScalar  one unit at a time, the lanes 16 at a time with psadbw where the compiler targets SSE2, else a loop.
// The multi-unit ways need 16-lane columns (w <= 16); 32-lane columns go one unit at a time.
// tests/rtl/column_costs_test.cpp holds each way against the definition.
#pragma once

#include <cstddef>
#include <cstdint>

namespace rtl {

enum class ColumnKernel { kBest, kSse2, kScalar };

// lanes: 16 (kNarrowLanes) or 32 (kColumnLanes).
void columnCosts(const std::uint8_t* left, const std::uint8_t* right, std::ptrdiff_t stride, int lanes, int units,
                 std::uint32_t* out, ColumnKernel kernel = ColumnKernel::kBest);

// True where this CPU runs the AVX2 way (kBest uses it).
bool columnCostsUseAvx2();

}  // namespace rtl
