// M4K packing against hand-computed cases, and the RAM model's port rules (its timing: m4k_ram_block_test.cpp).
#include <gtest/gtest.h>

#include <systemc>

#include "m4k_ram.hpp"

namespace {

TEST(M4kPacking, PicksTheCheapestConfiguration) {
  // 1024 x 64: 1K x 4 -> 1 x 16 = 16; 512 x 8 -> 2 x 8 = 16; 128 x 32 -> 8 x 2 = 16: 16 blocks.
  EXPECT_EQ(rtl::packIntoM4k(1024, 64).m4k_blocks, 16);
  // 640 x 64: 1K x 4 -> 16; 256 x 16 -> 3 x 4 = 12; 128 x 32 -> 5 x 2 = 10 (the cheapest).
  const rtl::MemoryFootprint f = rtl::packIntoM4k(640, 64);
  EXPECT_EQ(f.m4k_blocks, 10);
  EXPECT_EQ(f.block.depth, 128);
  EXPECT_EQ(f.bits, 640 * 64);
  // 4096 x 1 fits one block exactly; 4097 x 1 needs two.
  EXPECT_EQ(rtl::packIntoM4k(4096, 1).m4k_blocks, 1);
  EXPECT_EQ(rtl::packIntoM4k(4097, 1).m4k_blocks, 2);
  // 512 x 9 uses the parity bit: one block, not two.
  EXPECT_EQ(rtl::packIntoM4k(512, 9).m4k_blocks, 1);
  // 128 x 36: one block; 128 x 37: two.
  EXPECT_EQ(rtl::packIntoM4k(128, 36).m4k_blocks, 1);
  EXPECT_EQ(rtl::packIntoM4k(128, 37).m4k_blocks, 2);
  // 1024 x 16 (a w = 3 line buffer): 1K x 4 -> 4; 256 x 16 -> 4; 4 blocks.
  EXPECT_EQ(rtl::packIntoM4k(1024, 16).m4k_blocks, 4);
}

// Outside a simulation every call belongs to the same instant (edge 0): the port rules still hold.
TEST(M4kRam, AddressesOutsideTheMemoryAreAnError) {
  rtl::M4kRam ram(8, 2);
  const std::uint8_t w[2] = {1, 2};
  EXPECT_THROW(ram.read(8), sc_core::sc_report);
  EXPECT_THROW(ram.read(-1), sc_core::sc_report);
  EXPECT_THROW(ram.write(8, w), sc_core::sc_report);
  EXPECT_THROW(ram.write(-1, w), sc_core::sc_report);
  EXPECT_NO_THROW(ram.read(7));
  EXPECT_NO_THROW(ram.write(0, w));
}

TEST(M4kRam, OneReadAndOneWritePerEdge) {
  rtl::M4kRam ram(8, 2);
  const std::uint8_t w[2] = {1, 2};
  ram.read(1);
  EXPECT_THROW(ram.read(2), sc_core::sc_report);
  ram.write(1, w);
  EXPECT_THROW(ram.write(2, w), sc_core::sc_report);
}

TEST(M4kRam, NothingReadYetIsZero) {
  rtl::M4kRam ram(4, 3);
  const std::uint8_t w[3] = {7, 8, 9};
  ram.write(2, w);
  ram.read(2);  // same edge: q still shows the output register's reset value
  EXPECT_EQ(ram.q()[0], 0);
  EXPECT_EQ(ram.q()[2], 0);
}

}  // namespace
