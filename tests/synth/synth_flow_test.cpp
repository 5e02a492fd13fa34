// The carry-aware Cyclone flow (hdl/synth/) on small fixtures whose LE counts are known by hand, and the
// equivalence of its techmaps with the logic they replace.
#include <gtest/gtest.h>

#include "synth_support.hpp"

namespace {

using synth::Counts;
using synth::Netlist;
using synthtest::fixture;

class SynthFlow : public ::testing::Test {
 protected:
  void SetUp() override {
    yosys_ = synthtest::yosysOrEmpty();
    if (yosys_.empty()) GTEST_SKIP() << "yosys not installed (tools/setup.sh)";
  }
  Counts counts(const std::string& file, const std::string& top) {
    const nlohmann::json n = synthtest::synthesise(yosys_, scratch_.path(), {fixture(file).string()}, top);
    const Netlist netlist(n, top);
    EXPECT_TRUE(netlist.unmapped().empty());
    return netlist.inclusive(top);
  }
  std::string yosys_;
  synthtest::Scratch scratch_;
};

TEST_F(SynthFlow, RegisteredAdderIsOneLePerSumBitWithItsRegister) {
  // 8 + 8 bits into 9: 8 LEs on the chain and a 9th that takes the carry off it; each sum bit's register sits
  // in the LE that computes it.
  const Counts c = counts("adder8.v", "adder8");
  EXPECT_EQ(c.arith_les, 9);
  EXPECT_EQ(c.lut_les, 0);
  EXPECT_EQ(c.flip_flops, 9);
  EXPECT_EQ(c.packed_flip_flops, 9);
  EXPECT_EQ(c.logicElements(), 9);
}

TEST_F(SynthFlow, ComparatorIsOneBorrowChain) {
  // 15-bit a <= b: a + ~b on 16 LEs (both operands extended by a bit), the sign bit is the answer: no LUT.
  const Counts c = counts("compare15.v", "compare15");
  EXPECT_EQ(c.arith_les, 16);
  EXPECT_EQ(c.lut_les, 0);
  EXPECT_EQ(c.flip_flops, 1);
  EXPECT_EQ(c.logicElements(), 16);
}

TEST_F(SynthFlow, AbsoluteDifferenceFoldsTheComplementIntoTheAdder) {
  // a - b in 9 LEs, (d ^ s) + s in 8 LEs whose LUT halves take the XOR: 2 n + 1 = 17 LEs, no LUT left.
  const Counts c = counts("absdiff8.v", "absdiff8");
  EXPECT_EQ(c.arith_les, 17);
  EXPECT_EQ(c.absorbed_luts, 8);
  EXPECT_EQ(c.lut_les, 0);
  EXPECT_EQ(c.logicElements(), 17);
}

TEST_F(SynthFlow, RamWithRegisteredReadIsLeftForM4kPacking) {
  // 1024 x 64 = 65,536 bits: 16 blocks of 1K x 4 (or 256 x 16); the read register is the RAM's own.
  const Counts c = counts("ram_1k_x64.v", "ram_1k_x64");
  EXPECT_EQ(c.memory_bits, 65536);
  EXPECT_EQ(c.m4k_blocks, 16);
  EXPECT_EQ(c.flip_flops, 0);
  EXPECT_EQ(c.logicElements(), 0);
}

TEST_F(SynthFlow, FifoReadAsynchronouslyStaysInRegisters) {
  // 4 x 7 bits of registers loaded from the input (no LUT of their own), a 4:1 read mux per bit (2 or 3 LUTs)
  // and the four write enables.
  const Counts c = counts("fifo_async.v", "fifo_async");
  EXPECT_EQ(c.memory_bits, 0);
  EXPECT_EQ(c.m4k_blocks, 0);
  EXPECT_EQ(c.flip_flops, 28);
  EXPECT_EQ(c.packed_flip_flops, 0);
  EXPECT_GE(c.lut_les, 7 * 2);
  EXPECT_LE(c.lut_les, 7 * 3 + 4);
}

TEST_F(SynthFlow, HierarchyIsKeptAndCountedPerInstance) {
  // Two counters (8 and 10 bits: one LE each per bit, register inside), one AND for the second's enable, a
  // registered 8 x 8 product on an embedded multiplier (its 16 registers have no LUT of their own).
  const nlohmann::json n = synthtest::synthesise(yosys_, scratch_.path(), {fixture("counter_top.v").string()},
                                                 "counter_top");
  const Netlist netlist(n, "counter_top");
  const Counts c = netlist.inclusive("counter_top");
  EXPECT_EQ(c.arith_les, 18);
  EXPECT_EQ(c.lut_les, 1);
  EXPECT_EQ(c.flip_flops, 18 + 16);
  EXPECT_EQ(c.multipliers, 1);
  EXPECT_EQ(c.logicElements(), 18 + 1 + 16);
  int counters = 0;
  for (const auto& [name, m] : netlist.modules()) counters += m.base_name == "counter_unit";
  EXPECT_EQ(counters, 2);  // two parametrisations, counted apart
}

TEST_F(SynthFlow, TechmapsComputeWhatTheyReplace) {
  // The comparison, adder and carry-chain maps, with behavioural models of the LE cells, proved equal to the
  // original logic by SAT over all inputs.
  const std::string dir = synthtest::synthDir();
  const std::string script =
      "read_verilog " + fixture("arith_ops.v").string() +
      "\nproc\nrename arith_ops gold\n"
      "read_verilog " + fixture("arith_ops.v").string() +
      "\nproc\nrename arith_ops gate\n"
      "techmap -map " + dir + "/compare_map.v -map " + dir + "/add_map.v gate\n"
      "alumacc gate\n"
      "techmap -map " + dir + "/arith_map.v gate\n"
      "read_verilog " + fixture("cyclone_cells_sim.v").string() +
      "\nhierarchy\n"
      "flatten\ntechmap\nopt\n"
      "miter -equiv -flatten -make_assert gold gate miter\n"
      "sat -verify -prove-asserts miter\n";
  synthtest::runScript(yosys_, scratch_.path(), script);
  // And the map really produced carry-chain cells (the proof is not about untouched logic).
  const std::string count_script =
      "read_verilog -lib " + dir + "/cyclone_cells.v\nread_verilog " + fixture("arith_ops.v").string() +
      "\nproc\ntechmap -map " + dir + "/compare_map.v -map " + dir + "/add_map.v\nalumacc\ntechmap -map " + dir +
      "/arith_map.v\nopt_clean\nwrite_json cells.json\n";
  synthtest::runScript(yosys_, scratch_.path(), count_script);
  const Netlist netlist(synthtest::readJson(scratch_.path() / "cells.json"), "arith_ops");
  EXPECT_GT(netlist.inclusive("arith_ops").arith_les, 8 * 10);
}

}  // namespace
