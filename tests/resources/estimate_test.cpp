// The Cyclone II resource estimate: each helper against a hand count, each block's estimate against its formula,
// the reference configuration block by block, growth with w, D, P and the line width, M4K packing of the line
// buffers, and the device table and fit check.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cyclone2.hpp"
#include "../support/pipeline_config.hpp"
#include "resources.hpp"
#include "sad_unit.hpp"
#include "stereo_top.hpp"

namespace {


// Elaborates a top (never simulated; SystemC allows any number before sc_start) and returns its estimate.
rtl::ResourceEstimate estimateOf(const stereo::PipelineConfig& c) {
  rtl::StereoTop top(sc_core::sc_gen_unique_name("estimate_top"), c);
  return top.estimate();
}

const rtl::BlockResources& block(const rtl::ResourceEstimate& e, const std::string& suffix) {
  for (const rtl::BlockResources& b : e.blocks)
    if (b.block.size() >= suffix.size() && b.block.compare(b.block.size() - suffix.size(), suffix.size(), suffix) == 0)
      return b;
  throw std::runtime_error("no block " + suffix);
}

TEST(CostHelpers, MatchHandCounts) {
  using namespace rtl::cost;
  const rtl::Resources reg = registerBits(5);
  EXPECT_EQ(reg.logic_elements, 5);
  EXPECT_EQ(reg.luts, 0);
  EXPECT_EQ(reg.registers, 5);
  EXPECT_EQ(adder(12, false).logic_elements, 12);
  EXPECT_EQ(adder(12, true).logic_elements, 12);  // the result register shares the adder's LEs
  EXPECT_EQ(adder(12, true).registers, 12);
  EXPECT_EQ(absoluteDifference(8).logic_elements, 17);  // 9-LE subtraction + 8-LE conditional negate
  // 15-bit comparison: 16 LEs on the chain (operands extended by a bit), the sign is the answer; registered, the
  // register sits in the last LE.
  EXPECT_EQ(comparator(15).logic_elements, 16);
  EXPECT_EQ(comparator(15, true).logic_elements, 16);
  EXPECT_EQ(comparator(15, true).registers, 1);
  // Multiplexers, per bit: 2:1 one LUT, 4:1 two, 8:1 five, 16:1 ten, 19:1 twelve.
  EXPECT_EQ(mux(2, 1, false).luts, 1);
  EXPECT_EQ(mux(4, 1, false).luts, 2);
  EXPECT_EQ(mux(8, 1, false).luts, 5);
  EXPECT_EQ(mux(16, 1, false).luts, 10);
  EXPECT_EQ(mux(19, 9, true).logic_elements, 12 * 9);
  EXPECT_EQ(mux(1, 8, true).logic_elements, 8);  // no selection: just the register
  EXPECT_EQ(mux(1, 8, true).luts, 0);
  // Equality: 13 bits against a variable = 7 pair LUTs + a 2-LUT AND tree; 5 bits against a constant = 2 + 1.
  EXPECT_EQ(equality(13, false).logic_elements, 9);
  EXPECT_EQ(equality(5, true).logic_elements, 3);
  EXPECT_EQ(lutTree(1), 0);
  EXPECT_EQ(lutTree(4), 1);
  EXPECT_EQ(lutTree(12), 4);
  // Adder tree of 9 bytes: level 1 four 9-bit adders (36), level 2 two 10-bit (20), level 3 one 11-bit, the
  // root one 12-bit = 79 LEs; the 12-bit root result registered in the root's LEs.
  const rtl::Resources tree = adderTree(9, 8, true);
  EXPECT_EQ(tree.logic_elements, 79);
  EXPECT_EQ(tree.registers, 12);
  // Three bytes: a 9-bit and a 10-bit adder.
  EXPECT_EQ(adderTree(3, 8, false).logic_elements, 19);
  EXPECT_EQ(adderTree(3, 8, false).registers, 0);
  EXPECT_EQ(multiplier().multipliers, 1);
  EXPECT_EQ(multiplier().logic_elements, 0);
}

TEST(CostHelpers, ResourcesAddAndScale) {
  rtl::Resources a = rtl::cost::adder(4, true) + rtl::cost::memory(1024, 16) + rtl::cost::multiplier();
  EXPECT_EQ(a.logic_elements, 4);
  EXPECT_EQ(a.memory_bits, 16384);
  EXPECT_EQ(a.m4k_blocks, 4);
  const rtl::Resources b = a * 3;
  EXPECT_EQ(b.logic_elements, 12);
  EXPECT_EQ(b.registers, 12);
  EXPECT_EQ(b.m4k_blocks, 12);
  EXPECT_EQ(b.multipliers, 3);
  EXPECT_EQ(b.packedLowerBound(), 12);
  EXPECT_NE(a, b);
  EXPECT_EQ(a + a + a, b);
}

// One SAD unit's LEs, from the unit itself (the array's line is P of them).
long long unitLes(const stereo::PipelineConfig& c) {
  return rtl::SadUnit(sc_core::sc_gen_unique_name("unit"), c, 0).estimate().logic_elements;
}

// Hand-worked figures below; across windows and group counts the unit only grows (a wider window adds absolute
// differences and adder inputs, more groups add state and a wider operand select), and its registers are the
// state it reports.
TEST(SadUnitEstimate, GrowsWithTheWindowAndTheGroupsAndMatchesHandWorkedCases) {
  for (int p : {64, 32, 16, 4}) {
    long long previous = 0;
    for (int w = 3; w <= 31; w += 2) {
      const stereo::PipelineConfig c = testcfg::pipeline(w, 64, p, 1024);
      const rtl::SadUnit unit(sc_core::sc_gen_unique_name("unit"), c, 0);
      const rtl::Resources r = unit.estimate();
      EXPECT_GT(r.logic_elements, previous) << "w " << w << " P " << p;
      EXPECT_EQ(r.registers, unit.registerBits(c)) << "w " << w << " P " << p;
      previous = r.logic_elements;
    }
  }
  for (int w = 3; w <= 31; w += 2) {
    long long previous = 0;
    for (int p : {64, 32, 16, 4}) {
      const rtl::SadUnit unit(sc_core::sc_gen_unique_name("unit"), testcfg::pipeline(w, 64, p, 1024), 0);
      EXPECT_GT(unit.estimate().logic_elements, previous) << "w " << w << " P " << p;
      previous = unit.estimate().logic_elements;
    }
  }
  // w = 9, P = D (one group): 153 + 79 + 30 + the 9 x 12-bit column-cost history (108) = 370 LEs (the netlist of
  // hdl/sad_unit.v has the same 370). P = 16 (four groups): + a 4:1 select of 72 bits (144), three more groups of
  // state (3 x (108 + 15) = 369): 883.
  const stereo::PipelineConfig one_group = testcfg::pipeline(9, 64, 64, 1024);
  EXPECT_EQ(rtl::SadUnit(sc_core::sc_gen_unique_name("unit"), one_group, 0).estimate().logic_elements, 370);
  EXPECT_EQ(rtl::SadUnit(sc_core::sc_gen_unique_name("unit"), one_group, 0).estimate().registers, 12 + 15 + 108);
  const stereo::PipelineConfig four_groups = testcfg::pipeline(9, 64, 16, 1024);
  EXPECT_EQ(rtl::SadUnit(sc_core::sc_gen_unique_name("unit"), four_groups, 0).estimate().logic_elements, 883);
}

// w = 9, D = 64, P = 64, 1024-pixel lines, block by block (the derivations follow the code's comments).
TEST(TopEstimate, ReferenceConfigurationByHand) {
  const rtl::ResourceEstimate e = estimateOf(testcfg::pipeline(9, 64, 64, 1024));
  // FrameController (11-bit width, 14-bit height, 10-bit column, 13-bit row and lag, 5-bit credits): FIFOs
  // 2 x 52 + head mux 52 + counts 2 x 6, size checks 4 x 17, frame registers 25, position 23 + 10 + 13,
  // end of row 11 + 8 and of frame 14 + 9, tag comparisons 2 x 14 + 2 x 11 + 5 + 4, swept pixel 30, group 1 + 2,
  // flush 13 + 13 + 13 + 2 x 5, credits 5 + 5 + 6, slot 33, status 5, glue 24. The lag r W + r is a constant
  // product: no multiplier.
  EXPECT_EQ(block(e, "controller").resources.logic_elements,
            104 + 52 + 12 + 68 + 25 + 46 + 19 + 23 + 59 + 30 + 3 + 49 + 16 + 33 + 5 + 24);
  EXPECT_EQ(block(e, "controller").resources.multipliers, 0);
  // Line buffer: stage 1 = 7 control + 10 address + 8 pixel, stage 2 = 72 column + 7 control; 1024 x 64 bits.
  EXPECT_EQ(block(e, "left_lines").resources.logic_elements, 104);
  EXPECT_EQ(block(e, "left_lines").resources.memory_bits, 65536);
  EXPECT_EQ(block(e, "left_lines").resources.m4k_blocks, 16);
  // SadArray: window registers 8 x 9 x 65 = 4,680, 64 units x 370, three 7-bit slot stages.
  EXPECT_EQ(block(e, "sad_array.window").resources.logic_elements, 4680);
  EXPECT_EQ(block(e, "sad_array.unit").instances, 64);
  EXPECT_EQ(block(e, "sad_array.unit").resources.logic_elements, 64 * 370);
  EXPECT_EQ(block(e, "sad_array").resources.logic_elements, 4680 + 64 * 370 + 21);
  // WtaTree: a node of level l = a 16-LE comparator (15-bit costs) + a registered mux of the cost and the l - 1
  // index bits from below: 32 x 31 + 16 x 32 + 8 x 33 + 4 x 34 + 2 x 35 + 1 x 36; 6 levels x 7 slot bits; the
  // running winner's 15 + 6 + 7 register bits.
  EXPECT_EQ(block(e, "wta").resources.logic_elements, 992 + 512 + 264 + 136 + 70 + 36 + 42 + 28);
  // DisparityOutput (19 entries of 9 bits, 5-bit pointers and occupancy): pushed-data gating 7, entries 171, 19
  // write decodes of 6 bits (3 LUTs each), a 20:1 port mux of 9 bits (13 LUTs a bit), next head 5 + 3 + 5, tail
  // 5 + 3, occupancy 5 + 5 and three flags of 3, valid / credit / overflow 3.
  EXPECT_EQ(block(e, "output").resources.logic_elements, 7 + 171 + 57 + 117 + 13 + 8 + 10 + 9 + 3);
  EXPECT_EQ(e.total.logic_elements, 568 + 2 * 104 + 28381 + 2080 + 395);
  EXPECT_EQ(e.total.m4k_blocks, 32);
  EXPECT_EQ(e.total.multipliers, 0);
  // The detail lines are not counted twice.
  rtl::Resources sum;
  for (const rtl::BlockResources& b : e.blocks)
    if (!b.detail) sum += b.resources;
  EXPECT_EQ(sum, e.total);
}

TEST(TopEstimate, RegistersIncludeTheModelsCountedStorage) {
  // StereoTop::footprint()'s register_bits (window, SAD units, tree nodes, output FIFO) is part of the estimate's
  // registers; the rest is control and the slot's pipeline copies.
  for (int p : {64, 16, 1}) {
    rtl::StereoTop top(sc_core::sc_gen_unique_name("storage_top"), testcfg::pipeline(9, 64, p, 640));
    const rtl::Footprint f = top.footprint();
    EXPECT_GE(f.resources.total.registers, f.register_bits) << "P " << p;
    EXPECT_EQ(f.resources.total.memory_bits, f.line_buffers.bits);
    EXPECT_EQ(f.resources.total.m4k_blocks, f.line_buffers.m4k_blocks);
  }
}

TEST(TopEstimate, GrowsWithTheWindow) {
  long long previous = 0;
  for (int w = 3; w <= 31; w += 2) {
    const stereo::PipelineConfig c = testcfg::pipeline(w, 32, 32, 640);
    const rtl::ResourceEstimate e = estimateOf(c);
    EXPECT_GT(e.total.logic_elements, previous) << "w " << w;
    previous = e.total.logic_elements;
    EXPECT_EQ(block(e, "sad_array.window").resources.registers, 8LL * w * 33);
    EXPECT_EQ(block(e, "sad_array.unit").resources.logic_elements, 32 * unitLes(c));
    // Line buffers: w - 1 rows of 640 bytes each.
    EXPECT_EQ(e.total.memory_bits, 2LL * 640 * 8 * (w - 1));
  }
}

TEST(TopEstimate, GrowsWithTheDisparities) {
  long long previous = 0, previous_window = 0;
  for (int d : {8, 16, 32, 64, 128}) {
    const rtl::ResourceEstimate e = estimateOf(testcfg::pipeline(9, d, d, 1024));
    EXPECT_GT(e.total.logic_elements, previous) << "D " << d;
    previous = e.total.logic_elements;
    // The right-column shift register grows by 8 w per disparity; the tree by one node per unit.
    const long long window = block(e, "sad_array.window").resources.logic_elements;
    EXPECT_EQ(window, 8LL * 9 * (d + 1));
    if (previous_window > 0) {
      EXPECT_EQ(window - previous_window, 8LL * 9 * (d / 2));
    }
    previous_window = window;
    // Line buffers do not depend on D.
    EXPECT_EQ(e.total.m4k_blocks, 32);
  }
}

TEST(TopEstimate, GrowsWithTheParallelUnits) {
  // More units cost more datapath than they save in operand selects: the total rises with P at fixed D, while
  // the column-cost history (D x w x costBits bits in all) does not depend on P.
  long long previous = 0;
  for (int p : {1, 2, 4, 8, 16, 32, 64}) {
    const stereo::PipelineConfig c = testcfg::pipeline(9, 64, p, 1024);
    const rtl::ResourceEstimate e = estimateOf(c);
    EXPECT_GT(e.total.logic_elements, previous) << "P " << p;
    previous = e.total.logic_elements;
    EXPECT_EQ(block(e, "sad_array.unit").resources.logic_elements, p * unitLes(c)) << "P " << p;
    EXPECT_EQ(block(e, "sad_array.unit").resources.registers,
              p * 12LL + 64LL * (15 + 9 * 12)) << "P " << p;
  }
}

TEST(TopEstimate, LineBuffersPackIntoM4kAsComputedByHand) {
  struct Case {
    int window, max_width, blocks_per_buffer;
  };
  const std::vector<Case> cases{
      {9, 128, 2},    // 128 x 64: 128 x 32 -> 1 x 2
      {9, 256, 4},    // 256 x 64: 256 x 16 -> 1 x 4 (128 x 32: 2 x 2, the same)
      {9, 640, 10},   // 640 x 64: 128 x 32 -> 5 x 2 (256 x 16 would take 12)
      {9, 1024, 16},  // 1024 x 64: 1K x 4 -> 1 x 16
      {9, 4096, 64},  // 4096 x 64: 4K x 1 -> 64
      {3, 640, 3},    // 640 x 16: 256 x 16 -> 3 x 1
      {5, 1000, 8},   // 1000 x 32: 128 x 32 -> 8 x 1 (1K x 4: 1 x 8, the same)
      {11, 640, 15},  // 640 x 80: 256 x 16 -> 3 x 5 (128 x 32 and 128 x 36: 5 x 3; 512 x 9: 2 x 9 = 18)
      {31, 300, 21},  // 300 x 240: 128 x 36 -> 3 x 7 (128 x 32: 3 x 8 = 24)
  };
  for (const Case& k : cases) {
    const rtl::ResourceEstimate e = estimateOf(testcfg::pipeline(k.window, 16, 16, k.max_width));
    EXPECT_EQ(block(e, "left_lines").resources.m4k_blocks, k.blocks_per_buffer)
        << "w " << k.window << ", " << k.max_width << " pixels";
    EXPECT_EQ(block(e, "left_lines").resources.memory_bits, 8LL * (k.window - 1) * k.max_width);
    EXPECT_EQ(e.total.m4k_blocks, 2 * k.blocks_per_buffer);
  }
}

// disp12MaxDiff in the OpenCV mode adds BmLrCheck: its row memory is two M4K banks of D words of the code and a
// voted bit, its open votes D x (costBits + outputBits + 1) registers; the footprint counts the same memory.
TEST(TopEstimate, OpenCvLeftRightCheckAddsItsBlockAndTwoM4kBanks) {
  for (int d : {16, 64}) {
    stereo::PipelineConfig off = testcfg::pipeline(9, d, d, 640);
    off.mode = stereo::Mode::kOpenCvBm;
    stereo::PipelineConfig on = off;
    on.bm.disp12_max_diff = 1;
    const rtl::ResourceEstimate e_off = estimateOf(off), e_on = estimateOf(on);
    const rtl::Resources& check = block(e_on, "bm_lr_check").resources;
    const int word = on.bmConfig().outputBits() + 1;
    EXPECT_EQ(check.memory_bits, rtl::packIntoM4k(d, word).bits * 2) << "D " << d;
    EXPECT_EQ(check.m4k_blocks, 2) << "D " << d;
    EXPECT_EQ(e_on.total.m4k_blocks, e_off.total.m4k_blocks + 2) << "D " << d;
    EXPECT_GE(check.registers, static_cast<long long>(d) * (on.costBits() + word)) << "D " << d;
    EXPECT_GT(e_on.total.logic_elements, e_off.total.logic_elements + check.logic_elements - 1) << "D " << d;
    EXPECT_THROW(block(e_off, "bm_lr_check"), std::runtime_error);
    rtl::StereoTop top(sc_core::sc_gen_unique_name("footprint_top"), on);
    rtl::StereoTop plain(sc_core::sc_gen_unique_name("footprint_top"), off);
    EXPECT_EQ(top.footprint().line_buffers.m4k_blocks, plain.footprint().line_buffers.m4k_blocks + 2) << "D " << d;
  }
}

TEST(TopEstimate, GrowsWithTheLineWidth) {
  long long previous_bits = 0;
  int previous_blocks = 0;
  for (int width : {128, 256, 512, 640, 1024, 2048, 4096, 8192}) {
    const rtl::ResourceEstimate e = estimateOf(testcfg::pipeline(9, 64, 64, width));
    EXPECT_EQ(e.total.memory_bits, 2LL * width * 64);
    EXPECT_GT(e.total.memory_bits, previous_bits);
    EXPECT_GT(e.total.m4k_blocks, previous_blocks);
    previous_bits = e.total.memory_bits;
    previous_blocks = e.total.m4k_blocks;
  }
}

TEST(Cyclone2Table, HoldsTheHandbookFigures) {
  const std::vector<rtl::Cyclone2Device>& d = rtl::Cyclone2::devices();
  ASSERT_GE(d.size(), 6u);
  for (const rtl::Cyclone2Device& dev : d) EXPECT_EQ(dev.ram_bits, 4608LL * dev.m4k_blocks) << dev.name;
  const rtl::Cyclone2Device& ep2c70 = rtl::Cyclone2::find("EP2C70");
  EXPECT_EQ(ep2c70.logic_elements, 68416);
  EXPECT_EQ(ep2c70.m4k_blocks, 250);
  EXPECT_EQ(ep2c70.ram_bits, 1152000);
  EXPECT_EQ(ep2c70.multipliers, 150);
  EXPECT_EQ(rtl::Cyclone2::find("ep2c5").logic_elements, 4608);
  EXPECT_EQ(rtl::Cyclone2::find("EP2C8").multipliers, 18);
  EXPECT_EQ(rtl::Cyclone2::find("EP2C20").m4k_blocks, 52);
  EXPECT_EQ(rtl::Cyclone2::find("EP2C35").logic_elements, 33216);
  EXPECT_EQ(rtl::Cyclone2::find("EP2C50").multipliers, 86);
  EXPECT_EQ(std::string(rtl::Cyclone2::kDefaultDevice), "EP2C70");
  EXPECT_THROW(rtl::Cyclone2::find("EP3C16"), stereo::ConfigError);
}

TEST(Cyclone2Fit, FlipsAtEachCapacity) {
  const rtl::Cyclone2Device& dev = rtl::Cyclone2::find("EP2C20");
  rtl::Resources r;
  r.logic_elements = dev.logic_elements;
  r.m4k_blocks = dev.m4k_blocks;
  r.memory_bits = dev.ram_bits;
  r.multipliers = dev.multipliers;
  const rtl::DeviceFit full = rtl::Cyclone2::fit(r, dev);
  EXPECT_TRUE(full.fits);
  EXPECT_DOUBLE_EQ(full.le_utilisation, 1.0);
  EXPECT_DOUBLE_EQ(full.m4k_utilisation, 1.0);
  for (int which = 0; which < 4; ++which) {
    rtl::Resources over = r;
    if (which == 0) ++over.logic_elements;
    if (which == 1) ++over.m4k_blocks;
    if (which == 2) ++over.memory_bits;
    if (which == 3) ++over.multipliers;
    EXPECT_FALSE(rtl::Cyclone2::fit(over, dev).fits) << "resource " << which;
  }
}

TEST(Cyclone2Fit, ReferenceDesignFlipsWhereTheArithmeticSays) {
  // w = 9, D = 64, P = 64, 1024-pixel lines: 31,632 LEs (ReferenceConfigurationByHand) > EP2C20's 18,752 and
  // <= EP2C35's 33,216; P = 32 halves the tree and the per-unit datapath, still too much for the EP2C20.
  const rtl::Resources p64 = estimateOf(testcfg::pipeline(9, 64, 64, 1024)).total;
  const rtl::Resources p32 = estimateOf(testcfg::pipeline(9, 64, 32, 1024)).total;
  EXPECT_FALSE(rtl::Cyclone2::fit(p64, rtl::Cyclone2::find("EP2C20")).fits);
  EXPECT_TRUE(rtl::Cyclone2::fit(p64, rtl::Cyclone2::find("EP2C35")).fits);
  EXPECT_FALSE(rtl::Cyclone2::fit(p32, rtl::Cyclone2::find("EP2C20")).fits);
  EXPECT_TRUE(rtl::Cyclone2::fit(p32, rtl::Cyclone2::find("EP2C35")).fits);
  EXPECT_NEAR(rtl::Cyclone2::fit(p64, rtl::Cyclone2::find("EP2C70")).le_utilisation, 31632.0 / 68416.0, 1e-12);
  // Memory flips on the M4K count: 4096-pixel lines take 2 x 64 blocks, 8192-pixel lines 2 x 128 > 250.
  EXPECT_TRUE(rtl::Cyclone2::fit(estimateOf(testcfg::pipeline(9, 16, 16, 4096)).total, rtl::Cyclone2::find("EP2C70")).fits);
  const rtl::Resources wide = estimateOf(testcfg::pipeline(9, 16, 16, 8192)).total;
  EXPECT_EQ(wide.m4k_blocks, 256);
  EXPECT_FALSE(rtl::Cyclone2::fit(wide, rtl::Cyclone2::find("EP2C70")).fits);
}

}  // namespace

namespace {

TEST(TopEstimate, SgmRowMemoriesPackIntoM4kAndShowInTheTotal) {
  // SAD w 3, D 16, P 16, 128 pixels wide, P2 = 128: L_r <= 9 x 255 + 128 = 2423, 12 bits; a row path's word is
  // D + 1 = 17 of them, 204 bits: 128 x 36 blocks, 1 x 6 = 6 per row path (128 x 32: 7; 256 x 18: 12). The line
  // buffers (128 x 16 each) take one block each.
  stereo::PipelineConfig c = testcfg::pipeline(3, 16, 16, 128);
  const rtl::ResourceEstimate box = estimateOf(c);
  c.sad.aggregation = stereo::Aggregation::kSgm;
  c.sad.sgm_paths = stereo::sgm_path::kAll;
  c.sad.sgm_p1 = 16;
  c.sad.sgm_p2 = 128;
  ASSERT_EQ(c.sgmPathBits(), 12);
  rtl::StereoTop top("sgm_estimate_top", c);
  const rtl::ResourceEstimate e = top.estimate();
  EXPECT_EQ(box.total.m4k_blocks, 2);
  EXPECT_EQ(block(e, "sgm").resources.m4k_blocks, 3 * 6);
  EXPECT_EQ(block(e, "sgm").resources.memory_bits, 3LL * 128 * 17 * 12);
  EXPECT_EQ(block(e, "sgm.path_T").resources.m4k_blocks, 6);
  EXPECT_EQ(block(e, "sgm.path_L").resources.m4k_blocks, 0);
  EXPECT_EQ(e.total.m4k_blocks, 2 + 18);
  // The footprint the reports and the DSE read counts the same memories.
  EXPECT_EQ(top.footprint().line_buffers.m4k_blocks, e.total.m4k_blocks);
  // The aggregation's line is its own logic plus its path units (the detail lines).
  rtl::Resources parts = top.sgm->aggregation.estimateOwn();
  for (const char* path : {"sgm.path_L", "sgm.path_TL", "sgm.path_T", "sgm.path_TR"}) parts += block(e, path).resources;
  EXPECT_EQ(parts, block(e, "sgm").resources);
  // The tree compares S (4 x 2423: 14 bits) instead of the 12-bit window costs: it grows.
  EXPECT_GT(block(e, "wta").resources.logic_elements, block(box, "wta").resources.logic_elements);
  EXPECT_GT(e.total.logic_elements, box.total.logic_elements + block(e, "sgm").resources.logic_elements - 1);
}

}  // namespace
