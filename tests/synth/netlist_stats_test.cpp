// synth::Netlist on hand-written Yosys JSON netlists: what counts as an LE, which registers pack into the LE
// feeding them, which LUTs fold into an arithmetic LE, memories, multipliers, hierarchy, the deepest path.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <set>

#include "netlist_stats.hpp"
#include "stereo/errors.hpp"
#include "stereo_top.hpp"
#include "synth_report.hpp"

namespace {

using nlohmann::json;
using synth::Counts;
using synth::Netlist;

json cell(const std::string& type, json connections, json directions, json parameters = json::object()) {
  return json{{"type", type}, {"connections", connections}, {"port_directions", directions},
              {"parameters", parameters}};
}
json lut(std::vector<int> in, int out) {
  return cell("$lut", {{"A", in}, {"Y", {out}}}, {{"A", "input"}, {"Y", "output"}},
              {{"WIDTH", "00000000000000000000000000000010"}});
}
json ff(int d, int q) { return cell("$_DFF_P_", {{"C", {1}}, {"D", {d}}, {"Q", {q}}},
                                    {{"C", "input"}, {"D", "input"}, {"Q", "output"}}); }
json arith(json a, json b, json ci, int s, int co) {
  return cell("cyc_le_arith", {{"A", {a}}, {"B", {b}}, {"CI", {ci}}, {"S", {s}}, {"CO", {co}}},
              {{"A", "input"}, {"B", "input"}, {"CI", "input"}, {"S", "output"}, {"CO", "output"}});
}
json module(json cells, json ports = json::object()) { return json{{"ports", ports}, {"cells", cells}}; }

TEST(Netlist, RegisterPacksIntoTheLeOfItsOwnLutOnly) {
  // LUT 10 -> two registers (one packs, one needs its own LE); a register fed by another register: own LE.
  const json n{{"modules",
                {{"top", module({{"l", lut({2, 3}, 10)}, {"f1", ff(10, 20)}, {"f2", ff(10, 21)}, {"f3", ff(20, 22)}})}}}};
  const Counts c = Netlist(n, "top").inclusive("top");
  EXPECT_EQ(c.lut_les, 1);
  EXPECT_EQ(c.flip_flops, 3);
  EXPECT_EQ(c.packed_flip_flops, 1);
  EXPECT_EQ(c.logicElements(), 1 + 2);
  EXPECT_EQ(c.logicElementsPacked(), 3);
  EXPECT_EQ(c.logicElementsUnpacked(), 4);
}

TEST(Netlist, LutFoldsIntoArithmeticLeOnlyWhenItAloneFeedsItWithTwoSignals) {
  // (d ^ s) + s: LUT(d, s) -> A, B = s: two signals, folded. LUT(x, y) -> A with B = z: three, kept.
  // LUT(p, q) feeding an arithmetic LE and also a register: fanout 2, kept.
  const json n{{"modules",
                {{"top", module({{"x1", lut({2, 3}, 10)},
                                 {"a1", arith(10, 3, "0", 11, 12)},
                                 {"x2", lut({4, 5}, 13)},
                                 {"a2", arith(13, 6, "0", 14, 15)},
                                 {"x3", lut({7, 8}, 16)},
                                 {"a3", arith(16, "0", "0", 17, 18)},
                                 {"f", ff(16, 19)}})}}}};
  const Counts c = Netlist(n, "top").inclusive("top");
  EXPECT_EQ(c.absorbed_luts, 1);
  EXPECT_EQ(c.lut_les, 2);
  EXPECT_EQ(c.arith_les, 3);
}

TEST(Netlist, HierarchyMemoriesAndMultipliers) {
  const json mem = cell("$mem_v2", json::object(), json::object(),
                        {{"SIZE", "00000000000000000000001010000000"}, {"WIDTH", 64}});  // 640 x 64
  const json mul = cell("cyc_mult18", json::object(), json::object(), {{"A_WIDTH", 20}, {"B_WIDTH", 8}});
  const json n{{"modules",
                {{"top", module({{"u0", cell("$paramod\\leaf\\W=1", json::object(), json::object())},
                                 {"u1", cell("$paramod\\leaf\\W=1", json::object(), json::object())},
                                 {"m", mul}})},
                 {"$paramod\\leaf\\W=1", module({{"r", mem}, {"l", lut({2}, 3)}})},
                 {"cyc_mult18", json{{"attributes", {{"blackbox", "1"}}}}}}}};
  const Netlist net(n, "top");
  const Counts c = net.inclusive("top");
  EXPECT_EQ(c.memory_bits, 2 * 640 * 64);
  // 640 x 64 in 1K x 4 blocks: 16 each; in 512 x 8: 2 x 8 = 16; in 256 x 16: 3 x 4 = 12; in 128 x 32: 5 x 2 = 10.
  EXPECT_EQ(c.m4k_blocks, 2 * 10);
  EXPECT_EQ(c.multipliers, 2);  // 20 bits need two 18-bit halves
  EXPECT_EQ(c.lut_les, 2);
  EXPECT_EQ(net.occurrences().at("$paramod\\leaf\\W=1"), 2);
  EXPECT_EQ(net.modules().at("$paramod\\leaf\\W=1").base_name, "leaf");
}

TEST(Netlist, UnknownCellsAreListedNotCounted) {
  const json n{{"modules", {{"top", module({{"g", cell("$_XOR_", json::object(), json::object())}})}}}};
  const Netlist net(n, "top");
  ASSERT_EQ(net.unmapped().size(), 1u);
  EXPECT_EQ(net.unmapped()[0], "$_XOR_");
  EXPECT_EQ(net.inclusive("top").logicElements(), 0);
}

TEST(Netlist, DeepestPathCountsLesAndCarryHops) {
  // register 20 -> LUT -> 3-bit carry chain -> register: 4 LEs, 2 of them entered on the chain.
  const json n{{"modules",
                {{"top", module({{"q", ff(30, 20)},
                                 {"l", lut({20}, 10)},
                                 {"a0", arith(10, 2, "0", 11, 12)},
                                 {"a1", arith(3, 4, 12, 13, 14)},
                                 {"a2", arith(5, 6, 14, 30, 15)}})}}}};
  synth::DelayModel d;
  const Netlist net(n, "top", d);
  const synth::Path p = net.modules().at("top").deepest;
  EXPECT_EQ(p.les, 4);
  EXPECT_EQ(p.carry_hops, 2);
  EXPECT_DOUBLE_EQ(p.ns, 2 * (d.routing + d.lut) + d.carry + d.carry_to_sum);
}

TEST(Netlist, BaseNames) {
  EXPECT_EQ(Netlist::baseName("$paramod\\sad_unit\\WINDOW=9"), "sad_unit");
  EXPECT_EQ(Netlist::baseName("$paramod$3f2a\\wta_tree"), "wta_tree");
  EXPECT_EQ(Netlist::baseName("stereo_top"), "stereo_top");
}

TEST(Netlist, NotANetlistIsAnInputError) {
  EXPECT_THROW(Netlist(json::object(), "top"), stereo::InputError);
  EXPECT_THROW(Netlist(json{{"modules", json::object()}}, "top"), stereo::InputError);
}

// The HDL modules stereo_synth sets beside an estimate name blocks the SystemC model estimates: with census, SGM on
// all four paths, the left-right check and the median on, every block of the map exists (so lr_check,
// median_filter, sgm_aggregation and sgm_path_unit get theirs).
TEST(SynthReport, ModuleMapNamesEstimatedBlocks) {
  stereo::PipelineConfig config;
  config.sad.window = 5;
  config.sad.disparities = 16;
  config.parallel_units = 4;
  config.max_width = 128;
  config.sad.cost = stereo::CostFunction::kCensus;
  config.sad.census_window = 3;
  config.sad.lr_check = 1;
  config.sad.median = stereo::SadConfig::kMedianSize;
  config.sad.aggregation = stereo::Aggregation::kSgm;
  config.sad.sgm_paths = stereo::sgm_path::kAll;
  const rtl::StereoTop model("module_map", config);
  std::set<std::string> blocks;
  for (const rtl::BlockResources& b : model.estimate().blocks) blocks.insert(b.block);
  std::set<std::string> modules;
  for (const auto& [module, names] : synth::moduleBlocks()) {
    modules.insert(module);
    for (const std::string& name : names) EXPECT_EQ(blocks.count("module_map." + name), 1u) << module << " -> " << name;
  }
  for (const char* m : {"lr_check", "median_filter", "census_transform", "sgm_aggregation", "sgm_path_unit"})
    EXPECT_EQ(modules.count(m), 1u) << m;
}

}  // namespace
