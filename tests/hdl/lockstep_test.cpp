// The Verilog twin (hdl/) against the SystemC model, cycle for cycle: each run drives both from the same sources
// (same gaps, stalls and reset) and compares every output port of the two in every cycle; the SystemC model's
// output also goes through the scoreboard against the golden model. Every run must end with 0 divergences and
// 0 golden mismatches, and the Verilated model's derived widths must be stereo::PipelineConfig's.
// Configurations are small (Verilator compiles each once into the build's hdl-cache/, reused by every test).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "../tb/sim_support.hpp"
#include "case_config.hpp"
#include "hdl_model.hpp"
#include "matching_report.hpp"

namespace {

using simtest::SceneKind;

struct LockstepCase {
  const char* name;
  int window, disparities, units, max_width;
  std::vector<std::pair<int, int>> frame_sizes;  // back to back, in this order
  double gap = 0.0, stall = 0.0;
  long long reset_at = -1;
  SceneKind scene = SceneKind::kSynthetic;
  int census_window = 0;  // c with census cost (0: SAD)
  int lr_check = stereo::SadConfig::kOff;  // N with the left-right check
  bool median = false;                     // the 3 x 3 median
};

// gtest prints a case by its name (not its bytes) in test lists.
void PrintTo(const LockstepCase& c, std::ostream* os) { *os << c.name; }

void expectWidths(const tb::SimResult& r, const stereo::PipelineConfig& c) {
  ASSERT_TRUE(r.hdl_widths.has_value());
  const tb::hdl::Widths& w = *r.hdl_widths;
  EXPECT_EQ(w.window, c.sad.window);
  EXPECT_EQ(w.disparities, c.sad.disparities);
  EXPECT_EQ(w.parallel_units, c.parallel_units);
  EXPECT_EQ(w.max_width, c.max_width);
  EXPECT_EQ(w.cost_bits, c.costBits());
  EXPECT_EQ(w.column_cost_bits, c.columnCostBits());
  EXPECT_EQ(w.disparity_bits, c.disparityBits());
  EXPECT_EQ(w.column_bits, c.columnBits());
  EXPECT_EQ(w.wta_levels, c.wtaLevels());
  EXPECT_EQ(w.sweeps, c.sweeps());
  EXPECT_EQ(w.group_bits, stereo::PipelineConfig::bitsFor(static_cast<std::uint32_t>(c.sweeps() - 1)));
  EXPECT_EQ(w.pipeline_latency, rtl::Timing::pipelineLatency(c));
  EXPECT_EQ(w.fifo_depth, rtl::Timing::outputFifoDepth(c));
  EXPECT_EQ(w.cost, c.sad.census() ? 1 : 0);
  if (c.sad.census()) {
    EXPECT_EQ(w.census_window, c.sad.census_window);
  }
  EXPECT_EQ(w.element_bits, c.bufferedPixelBits());
  EXPECT_EQ(w.lane_bits, c.pixelCostBits());
  EXPECT_EQ(w.census_radius, c.sad.censusRadius());
  EXPECT_EQ(w.lr_check, c.sad.lrCheck() ? c.sad.lr_check : -1);
  EXPECT_EQ(w.median, c.sad.medianFilter() ? stereo::SadConfig::kMedianSize : 0);
  EXPECT_EQ(w.aggregation, c.sad.sgm() ? 1 : 0);
  EXPECT_EQ(w.aggregated_cost_bits, c.aggregatedCostBits());
  EXPECT_EQ(w.sgm_min_width, c.sgmMinWidth());
  if (c.sad.sgm()) {
    EXPECT_EQ(w.sgm_paths, static_cast<int>(c.sad.sgm_paths));
    EXPECT_EQ(w.sgm_p1, c.sad.sgm_p1);
    EXPECT_EQ(w.sgm_p2, c.sad.sgm_p2);
    EXPECT_EQ(w.sgm_path_bits, c.sgmPathBits());
  }
}

// The three configurations with the left-right check and/or the median (each one Verilator build, shared by the
// tests below): the check alone with P = D; the median alone with P < D; census with both and P < D.
LockstepCase lrCase() { return LockstepCase{"lr1_w5_d16_p16_two_sizes", 5, 16, 16, 128, {{48, 32}, {53, 29}, {48, 32}},
                                            0.0, 0.0, -1, SceneKind::kSynthetic, 0, 1, false}; }
LockstepCase medianCase() { return LockstepCase{"median_w5_d16_p4_stalls", 5, 16, 4, 128, {{48, 32}, {48, 32}}, 0.0,
                                                0.3, -1, SceneKind::kSynthetic, 0, stereo::SadConfig::kOff, true}; }
LockstepCase censusLrMedianCase() {
  return LockstepCase{"census_c3_w3_d8_p4_lr0_median_gaps_stalls_reset", 3, 8, 4, 64, {{48, 32}, {48, 32}, {41, 23}},
                      0.2, 0.3, 4500, SceneKind::kSynthetic, 3, 0, true};
}

// A lockstep case with SGM aggregation: the paths (sgm_path bits) and the penalties beside the case.
struct SgmCase {
  LockstepCase base;
  unsigned paths;
  int p1 = 72, p2 = 288;
};
void PrintTo(const SgmCase& c, std::ostream* os) { *os << c.base.name; }

stereo::PipelineConfig sgmConfig(const SgmCase& k) {
  stereo::PipelineConfig c = hdltest::caseConfig(k.base);
  c.sad.aggregation = stereo::Aggregation::kSgm;
  c.sad.sgm_paths = k.paths;
  c.sad.sgm_p1 = k.p1;
  c.sad.sgm_p2 = k.p2;
  c.validate();
  return c;
}

// Every run: no divergence over every cycle, the SystemC side bit-exact with the golden model, the twin's widths
// PipelineConfig's, a reset abandoning a frame, and without gaps, stalls or reset the timing formulas.
void expectLockstep(const LockstepCase& k, const stereo::PipelineConfig& config) {
  tb::SimOptions options;
  options.config = config;
  options.model = tb::Model::kLockstep;
  options.input_gap_probability = k.gap;
  options.output_stall_probability = k.stall;
  options.reset_at_cycle = k.reset_at;
  options.seed = 7;
  std::vector<tb::Frame> frames;
  std::uint32_t seed = 1;
  for (const auto& [w, h] : k.frame_sizes)
    frames.push_back(simtest::makeFrame(k.scene, w, h, seed++, options.config.sad));
  const tb::SimResult r = tb::runSimulation(options, frames);

  EXPECT_TRUE(r.lockstep.enabled);
  EXPECT_FALSE(r.lockstep.first.has_value()) << r.lockstep.first->describe();
  EXPECT_EQ(r.lockstep.divergences, 0);
  EXPECT_EQ(r.lockstep.compared_cycles, r.simulated_cycles);
  simtest::expectVerified(r);
  expectWidths(r, options.config);
  if (k.reset_at >= 0) {
    EXPECT_GE(r.abandonedFrames(), 1);
  }
  if (k.gap == 0.0 && k.stall == 0.0 && k.reset_at < 0)
    simtest::expectTimingFormulas(r, options.config, k.frame_sizes[0].first, k.frame_sizes[0].second);
}

class Lockstep : public ::testing::TestWithParam<LockstepCase> {};
TEST_P(Lockstep, NoDivergenceAndBitExact) { expectLockstep(GetParam(), hdltest::caseConfig(GetParam())); }

// P < D with D / P = 2, 4 and 8, odd sizes, frames of different sizes back to back, gaps, stalls, a reset
// in the middle of a frame, a non-power-of-two tree, one unit and one disparity, and scenes built to tie.
INSTANTIATE_TEST_SUITE_P(
    Configs, Lockstep,
    ::testing::Values(
        LockstepCase{"w5_d16_p16_two_sizes", 5, 16, 16, 128, {{67, 23}, {101, 17}, {67, 23}}},
        LockstepCase{"w5_d16_p8_odd", 5, 16, 8, 128, {{77, 19}, {77, 19}}},
        LockstepCase{"w3_d16_p4_gaps_stalls", 3, 16, 4, 128, {{61, 13}, {45, 9}}, 0.3, 0.4},
        LockstepCase{"w5_d16_p2_two_sizes", 5, 16, 2, 128, {{41, 11}, {53, 9}}},
        LockstepCase{"w7_d32_p32_stalls", 7, 32, 32, 64, {{63, 15}, {63, 15}}, 0.0, 0.6},
        LockstepCase{"w5_d24_p3_gaps", 5, 24, 3, 64, {{49, 13}}, 0.5},
        LockstepCase{"w9_d32_p8_reset", 9, 32, 8, 128, {{75, 21}, {75, 21}, {61, 17}, {75, 21}}, 0.1, 0.1, 5000},
        LockstepCase{"w5_d16_p16_reset_stripes", 5, 16, 16, 128, {{64, 17}, {64, 17}, {64, 17}}, 0.0, 0.0, 1500,
                     SceneKind::kStripes},
        LockstepCase{"w3_d1_p1_noise", 3, 1, 1, 64, {{37, 9}, {40, 7}}, 0.2, 0.2, -1, SceneKind::kNoise},
        LockstepCase{"w5_d16_p4_flat", 5, 16, 4, 128, {{64, 17}}, 0.0, 0.0, -1, SceneKind::kFlat},
        // Census cost (census_transform per image, census-vector line buffers, Hamming lanes): P < D with two
        // sizes back to back; P = D with gaps, stalls and a reset in the middle of the second frame.
        LockstepCase{"census_c5_w5_d16_p4_two_sizes", 5, 16, 4, 128, {{48, 24}, {53, 19}}, 0.0, 0.0, -1,
                     SceneKind::kSynthetic, 5},
        LockstepCase{"census_c3_w3_d8_p8_gaps_stalls_reset", 3, 8, 8, 64, {{48, 24}, {48, 24}, {41, 15}}, 0.3, 0.4,
                     2600, SceneKind::kSynthetic, 3},
        // Left-right check and median (lr_check, median_filter, the controller's delayed output): the check with
        // P = D, frames of two sizes back to back (and the timing formulas); the median with P < D and output
        // stalls; census with the check (N = 0) and the median, P < D, gaps, stalls and a reset in the second frame.
        lrCase(), medianCase(), censusLrMedianCase()),
    [](const ::testing::TestParamInfo<LockstepCase>& info) { return std::string(info.param.name); });

constexpr unsigned kL = stereo::sgm_path::kLeft, kTL = stereo::sgm_path::kTopLeft, kT = stereo::sgm_path::kTop,
                   kTR = stereo::sgm_path::kTopRight, kAll = stereo::sgm_path::kAll;

// SGM (sgm_aggregation, sgm_path_unit, the controller's SGM fields): each path alone and all four, five Verilator
// builds (one per configuration; the L one is also HdlCli.SgmRunsInTheHdl's): the L path's one-cycle loop at
// P = D and its M register at P < D (all four), each row path with its memory (TL with census and P < D, T with the
// check and the median and D / P = 4, TR at D / P = 3 and frames of the narrowest width D + w), odd sizes, frames of
// different sizes back to back, gaps, stalls (heavy enough at D / P = 2 to use up the output credits, so an emitting
// pixel waits for its credit before its first group), resets in the middle of a frame, penalties other than the
// defaults.
SgmCase sgmLeftCase() {
  return SgmCase{{"sgm_L_w5_d8_p8_two_sizes", 5, 8, 8, 128, {{40, 20}, {33, 13}}}, kL};
}
SgmCase sgmAllCase() {
  return SgmCase{{"sgm_all_census_c3_w3_d8_p4_lr1_median_stalls_two_sizes", 3, 8, 4, 64, {{36, 18}, {29, 15}}, 0.0,
                  0.7, -1, SceneKind::kSynthetic, 3, 1, true},
                 kAll, 9, 40};
}
class LockstepSgm : public ::testing::TestWithParam<SgmCase> {};
TEST_P(LockstepSgm, NoDivergenceAndBitExact) { expectLockstep(GetParam().base, sgmConfig(GetParam())); }
INSTANTIATE_TEST_SUITE_P(
    Configs, LockstepSgm,
    ::testing::Values(
        sgmLeftCase(),
        SgmCase{{"sgm_L_w5_d8_p8_gaps_stalls_reset", 5, 8, 8, 128, {{40, 20}, {40, 20}, {27, 14}}, 0.3, 0.3, 1200}, kL},
        SgmCase{{"sgm_TL_census_c3_w3_d8_p4_gaps_stalls", 3, 8, 4, 64, {{29, 15}, {29, 15}}, 0.3, 0.4, -1,
                 SceneKind::kSynthetic, 3},
                kTL},
        SgmCase{{"sgm_T_w3_d8_p2_lr0_median_reset", 3, 8, 2, 64, {{30, 14}, {30, 14}, {25, 12}}, 0.1, 0.1, 2500,
                 SceneKind::kSynthetic, 0, 0, true},
                kT},
        SgmCase{{"sgm_TR_w5_d6_p2_odd", 5, 6, 2, 64, {{31, 13}, {25, 11}}}, kTR, 20, 100},
        SgmCase{{"sgm_TR_w5_d6_p2_narrowest_noise", 5, 6, 2, 64, {{11, 9}, {11, 9}, {12, 7}}, 0.2, 0.2, -1,
                 SceneKind::kNoise},
                kTR, 20, 100},
        sgmAllCase(),
        SgmCase{{"sgm_all_census_c3_w3_d8_p4_lr1_median_stripes_reset", 3, 8, 4, 64, {{36, 18}, {36, 18}, {24, 12}},
                 0.2, 0.2, 1500, SceneKind::kStripes, 3, 1, true},
                kAll, 9, 40}),
    [](const ::testing::TestParamInfo<SgmCase>& info) { return std::string(info.param.base.name); });

// The checker is only trusted once it has failed: the HDL's disp_data changed (bit 0 flipped, from cycle 300 on,
// a test-only hook) must end the run at that cycle on that port, with both values, and fail it.
TEST(LockstepChecker, NamesTheFirstDivergence) {
  tb::SimOptions options;
  options.config = simtest::pipeline(5, 16, 16, 128);
  options.model = tb::Model::kLockstep;
  options.lockstep_tamper.disp_data_from_cycle = 300;
  std::vector<tb::Frame> frames{simtest::makeFrame(SceneKind::kSynthetic, 67, 23, 1, options.config.sad)};
  const tb::SimResult r = tb::runSimulation(options, frames);
  ASSERT_TRUE(r.lockstep.first.has_value());
  EXPECT_EQ(r.lockstep.first->cycle, 300);
  EXPECT_EQ(r.lockstep.first->port, "disp_data");
  EXPECT_EQ(r.lockstep.first->systemc ^ r.lockstep.first->hdl, 1);
  EXPECT_EQ(r.lockstep.divergences, 1);
  EXPECT_EQ(r.lockstep.compared_cycles, 301);  // cycles 0 .. 300
  EXPECT_FALSE(r.passed());
  EXPECT_NE(r.lockstep.first->describe().find("cycle 300, port disp_data"), std::string::npos);
}

// The same with census cost (the c = w = 3 configuration of the suite above, so no extra Verilator build).
TEST(LockstepChecker, NamesTheFirstDivergenceWithCensus) {
  tb::SimOptions options;
  options.config = simtest::pipeline(3, 8, 8, 64);
  options.config.sad.cost = stereo::CostFunction::kCensus;
  options.config.sad.census_window = 3;
  options.model = tb::Model::kLockstep;
  options.lockstep_tamper.disp_data_from_cycle = 400;
  std::vector<tb::Frame> frames{simtest::makeFrame(SceneKind::kSynthetic, 48, 24, 1, options.config.sad)};
  const tb::SimResult r = tb::runSimulation(options, frames);
  ASSERT_TRUE(r.lockstep.first.has_value());
  EXPECT_EQ(r.lockstep.first->cycle, 400);
  EXPECT_EQ(r.lockstep.first->port, "disp_data");
  EXPECT_EQ(r.lockstep.divergences, 1);
  EXPECT_FALSE(r.passed());
}

// The checker fails on the new blocks' output too: with census, the check and the median, the HDL's disp_invalid
// (the check's and the region's verdict) inverted from cycle 2000 on (inside the first frame's outputs) must end
// the run there, on that port.
TEST(LockstepChecker, NamesTheFirstDivergenceWithTheCheckAndTheMedian) {
  LockstepCase k = censusLrMedianCase();
  tb::SimOptions options;
  options.config = hdltest::caseConfig(k);
  options.model = tb::Model::kLockstep;
  options.lockstep_tamper.disp_invalid_from_cycle = 2000;
  std::vector<tb::Frame> frames{simtest::makeFrame(SceneKind::kSynthetic, 48, 32, 1, options.config.sad)};
  const tb::SimResult r = tb::runSimulation(options, frames);
  ASSERT_TRUE(r.lockstep.first.has_value());
  EXPECT_EQ(r.lockstep.first->cycle, 2000);
  EXPECT_EQ(r.lockstep.first->port, "disp_invalid");
  EXPECT_EQ(r.lockstep.first->systemc ^ r.lockstep.first->hdl, 1);
  EXPECT_EQ(r.lockstep.divergences, 1);
  EXPECT_EQ(r.lockstep.compared_cycles, 2001);
  EXPECT_FALSE(r.passed());
}

// The lockstep comparison catches a fault inside the SGM datapath: a copy of hdl/ whose path cells leave P1 out of
// the d - 1 neighbour's term (L(q, d - 1) instead of L(q, d - 1) + P1), built as its own plugin (the cache key reads
// the files), must diverge from the SystemC model on the L path's configuration and fail the run, while the SystemC
// side stays bit-exact with the golden model.
TEST(LockstepChecker, CatchesABrokenSgmPathCell) {
  namespace fs = std::filesystem;
  const tb::hdl::Toolchain tools = tb::hdl::defaultToolchain();
  const fs::path copy = fs::temp_directory_path() / ("stereo_sgm_tamper_" + std::to_string(::getpid()));
  fs::remove_all(copy);
  fs::copy(tools.hdl_dir, copy, fs::copy_options::recursive);
  const fs::path cell = copy / "sgm_path_unit.v";
  std::string text;
  {
    std::ifstream in(cell);
    std::ostringstream all;
    all << in.rdbuf();
    text = all.str();
  }
  const std::string good = "assign lower = {1'b0, prev[(d-1)*B +: B]} + P1_W;";
  const std::size_t at = text.find(good);
  ASSERT_NE(at, std::string::npos) << "the tampered line is no longer in sgm_path_unit.v";
  text.replace(at, good.size(), "assign lower = {1'b0, prev[(d-1)*B +: B]};");
  std::ofstream(cell) << text;
  ::setenv("STEREO_HDL_DIR", copy.c_str(), 1);

  const SgmCase k = sgmLeftCase();
  tb::SimOptions options;
  options.config = sgmConfig(k);
  options.model = tb::Model::kLockstep;
  std::vector<tb::Frame> frames;
  std::uint32_t seed = 1;
  for (const auto& [w, h] : k.base.frame_sizes)
    frames.push_back(simtest::makeFrame(k.base.scene, w, h, seed++, options.config.sad));
  const tb::SimResult r = tb::runSimulation(options, frames);
  ::unsetenv("STEREO_HDL_DIR");
  fs::remove_all(copy);
  ASSERT_TRUE(r.lockstep.first.has_value());
  EXPECT_EQ(r.lockstep.first->port, "disp_data");
  EXPECT_GE(r.lockstep.divergences, 1);
  EXPECT_EQ(r.golden_mismatches, 0);
  EXPECT_FALSE(r.passed());
}

// --model hdl with the check: the Verilated model alone, bit-exact with the golden model through the scoreboard, and
// the fraction of the region it rejected (report.json's accuracy.lr_rejected) that of the golden maps; the check
// rejects pixels on these scenes (it is not idle). (One simulation per process: the SystemC run's equality is the
// lockstep case above and HdlCli.CheckRejectedFractionAsSystemc.)
TEST(HdlModel, CheckRejectsWhatTheGoldenModelRejects) {
  const LockstepCase k = lrCase();
  tb::SimOptions options;
  options.config = hdltest::caseConfig(k);
  options.model = tb::Model::kHdl;
  std::vector<tb::Frame> frames;
  std::uint32_t seed = 1;
  for (const auto& [w, h] : k.frame_sizes) frames.push_back(simtest::makeFrame(k.scene, w, h, seed++, options.config.sad));
  const tb::SimResult r = tb::runSimulation(options, frames);
  EXPECT_FALSE(r.lockstep.enabled);
  simtest::expectVerified(r);
  expectWidths(r, options.config);
  ASSERT_EQ(r.outputs.size(), frames.size());
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const double hdl = tb::lrRejectedFraction(r.outputs[f], options.config.sad);
    EXPECT_EQ(hdl, tb::lrRejectedFraction(frames[f].expected, options.config.sad)) << "frame " << f;
    EXPECT_GT(hdl, 0.0) << "frame " << f;
  }
}

// --model hdl: the Verilated model alone under the same sources, monitors, scoreboard and watchdog, with the
// same timing as the formulas.
TEST(HdlModel, AloneBitExactWithTheFormulas) {
  tb::SimOptions options;
  options.config = simtest::pipeline(5, 16, 4, 128);
  options.model = tb::Model::kHdl;
  std::vector<tb::Frame> frames{simtest::makeFrame(SceneKind::kSynthetic, 64, 17, 3, options.config.sad),
                                simtest::makeFrame(SceneKind::kSynthetic, 64, 17, 4, options.config.sad)};
  const tb::SimResult r = tb::runSimulation(options, frames);
  EXPECT_FALSE(r.lockstep.enabled);
  simtest::expectVerified(r);
  simtest::expectTimingFormulas(r, options.config, 64, 17);
  expectWidths(r, options.config);
}

}  // namespace
