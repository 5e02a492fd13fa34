// rtl::columnCosts (rtl_model/column_costs.hpp), each of its ways (AVX2 where this CPU has it, SSE2, one unit at
// a time) against the definition: for unit u, the sum over the lanes of |left[k] - right_u[k]|, right_u lying
// u * stride bytes below unit 0's column. Random columns with the extreme values 0 and 255 among them, every unit
// count from 1 to 70 (so each way's remainder path runs), both lane counts.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <random>
#include <vector>

#include "column_costs.hpp"
#include "stream.hpp"

namespace {

std::vector<std::uint32_t> byDefinition(const std::uint8_t* left, const std::uint8_t* right, std::ptrdiff_t stride,
                                        int lanes, int units) {
  std::vector<std::uint32_t> sums(static_cast<std::size_t>(units), 0);
  for (int u = 0; u < units; ++u)
    for (int k = 0; k < lanes; ++k)
      sums[static_cast<std::size_t>(u)] += static_cast<std::uint32_t>(std::abs(left[k] - right[k - u * stride]));
  return sums;
}

void expectEveryWayAsDefined(int lanes) {
  std::mt19937 rng(lanes);
  std::uniform_int_distribution<int> byte(0, 255);
  const auto draw = [&] {
    const int r = byte(rng);
    return static_cast<std::uint8_t>(r < 16 ? 0 : r > 240 ? 255 : r);
  };
  const std::ptrdiff_t stride = lanes;  // WindowRegisters stores one column per `lanes` bytes
  for (int units = 1; units <= 70; ++units) {
    std::vector<std::uint8_t> left(static_cast<std::size_t>(lanes));
    std::vector<std::uint8_t> ring(static_cast<std::size_t>(units * stride));
    for (auto& b : left) b = draw();
    for (auto& b : ring) b = draw();
    const std::uint8_t* right = ring.data() + (units - 1) * stride;  // unit 0's column; unit u's lies below
    const std::vector<std::uint32_t> want = byDefinition(left.data(), right, stride, lanes, units);
    for (rtl::ColumnKernel kernel : {rtl::ColumnKernel::kBest, rtl::ColumnKernel::kSse2, rtl::ColumnKernel::kScalar}) {
      std::vector<std::uint32_t> got(static_cast<std::size_t>(units), 0xDEADBEEF);
      rtl::columnCosts(left.data(), right, stride, lanes, units, got.data(), kernel);
      EXPECT_EQ(got, want) << "lanes " << lanes << ", units " << units << ", way " << static_cast<int>(kernel);
    }
  }
}

TEST(ColumnCosts, EveryWayEqualsTheDefinitionOn16Lanes) {
  if (!rtl::columnCostsUseAvx2()) std::cout << "note: this CPU has no AVX2; kBest is the SSE2 way here\n";
  expectEveryWayAsDefined(rtl::kNarrowLanes);
}
TEST(ColumnCosts, EveryWayEqualsTheDefinitionOn32Lanes) { expectEveryWayAsDefined(rtl::kColumnLanes); }

}  // namespace
