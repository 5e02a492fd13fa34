// Exported vectors (vector_export.hpp) under Icarus Verilog, a 4-state event-driven simulator: each run records
// its stimulus and expected beats, writes the self-checking bench and runs its run_icarus.sh, which must pass
// with every beat as expected and no X or Z on any output (gaps, stalls, a mid-frame reset, frames of different
// sizes, census, the check, the median, P = D and P < D, and one run of the Verilated twin in lockstep). The
// bench's own checks are each seen failing: a tampered expected beat, a beat too many, a beat missing, and an X
// on an output after a scratch copy of the design loses a power-up value.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../support/tool_run.hpp"
#include "../tb/sim_support.hpp"
#include "case_config.hpp"

namespace {

namespace fs = std::filesystem;
using simtest::SceneKind;

struct VectorCase {
  const char* name;
  int window, disparities, units, max_width;
  std::vector<std::pair<int, int>> frame_sizes;  // back to back, in this order
  double gap = 0.0, stall = 0.0;
  long long reset_at = -1;
  int census_window = 0;                   // c with census cost (0: SAD)
  int lr_check = stereo::SadConfig::kOff;  // N with the left-right check
  bool median = false;
  tb::Model model = tb::Model::kSystemC;
  unsigned sgm_paths = 0;  // SGM on these paths (default penalties); 0: box
};
void PrintTo(const VectorCase& c, std::ostream* os) { *os << c.name; }

fs::path scratchDir() {
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::string safe = name;
  for (char& ch : safe)
    if (ch == '/') ch = '_';
  const fs::path dir = fs::temp_directory_path() / ("stereo_vectors_" + safe + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

// One run of the case, exported into dir; the run itself must pass.
tb::VectorRecorder exportRun(const VectorCase& k, const fs::path& dir) {
  tb::SimOptions options;
  options.config = hdltest::caseConfig(k);
  if (k.sgm_paths != 0) {
    options.config.sad.aggregation = stereo::Aggregation::kSgm;
    options.config.sad.sgm_paths = k.sgm_paths;
  }
  options.model = k.model;
  options.input_gap_probability = k.gap;
  options.output_stall_probability = k.stall;
  options.reset_at_cycle = k.reset_at;
  options.seed = 11;
  tb::VectorRecorder recorder;
  options.vectors = &recorder;
  std::vector<tb::Frame> frames;
  std::uint32_t seed = 3;
  for (const auto& [w, h] : k.frame_sizes)
    frames.push_back(simtest::makeFrame(SceneKind::kSynthetic, w, h, seed++, options.config.sad));
  const tb::SimResult r = tb::runSimulation(options, frames);
  simtest::expectVerified(r);
  if (k.reset_at >= 0) {
    EXPECT_GE(r.abandonedFrames(), 1);
  }
  EXPECT_EQ(static_cast<long long>(recorder.stimulus().size()), r.simulated_cycles);
  EXPECT_EQ(static_cast<long long>(recorder.beats().size()), r.compared_pixels);
  tb::writeVectors(dir.string(), recorder, {options.config, options.clock_mhz, r.dut_error, r.dut_error_code});
  return recorder;
}

tooltest::ToolRun runIcarus(const fs::path& dir) {
  return tooltest::runTool(dir / "run_icarus.sh", {}, dir);
}

bool haveIcarus() { return std::system("command -v iverilog >/dev/null 2>&1 && command -v vvp >/dev/null 2>&1") == 0; }

std::vector<std::string> readLines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}
void writeLines(const fs::path& path, const std::vector<std::string>& lines) {
  std::ofstream out(path);
  for (const std::string& l : lines) out << l << '\n';
}

// Replaces `from` by `to` in the file, which must contain it.
void edit(const fs::path& path, const std::string& from, const std::string& to) {
  std::string text = tooltest::readText(path);
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from << " not in " << path;
  text.replace(at, from.size(), to);
  std::ofstream(path) << text;
}

class Vectors : public ::testing::TestWithParam<VectorCase> {
 protected:
  void SetUp() override {
    if (!haveIcarus()) GTEST_SKIP() << "iverilog not installed (tools/setup.sh installs it)";
    dir_ = scratchDir();
  }
  void TearDown() override {
    if (!HasFailure() && !dir_.empty()) fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_P(Vectors, PassUnderIcarusWithoutXOrMismatch) {
  const VectorCase& k = GetParam();
  const tb::VectorRecorder recorder = exportRun(k, dir_);
  ASSERT_FALSE(HasFailure());
  for (const char* f : {"tb_stereo_top.v", "stimulus.hex", "expected.hex", "files.f", "run_icarus.sh",
                        "hdl/stereo_top.v", "hdl/stereo_ctrl.vh"})
    EXPECT_TRUE(fs::exists(dir_ / f)) << f;
  EXPECT_EQ(readLines(dir_ / "stimulus.hex").size(), recorder.stimulus().size());
  EXPECT_EQ(readLines(dir_ / "expected.hex").size(), recorder.beats().size());
  const tooltest::ToolRun r = runIcarus(dir_);
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.out.find("FAIL"), std::string::npos) << r.out;
  const std::string pass = "PASS: tb_stereo_top: " + std::to_string(recorder.beats().size()) +
                           " beats as expected over " + std::to_string(recorder.stimulus().size()) +
                           " cycles, no X or Z on any output";
  EXPECT_NE(r.out.find(pass), std::string::npos) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    Configs, Vectors,
    ::testing::Values(
        VectorCase{"sad_w5_d16_p16_gaps_stalls", 5, 16, 16, 64, {{40, 12}, {40, 12}}, 0.2, 0.3},
        VectorCase{"sad_w5_d16_p4_three_sizes", 5, 16, 4, 64, {{40, 12}, {26, 9}, {45, 11}}, 0.0, 0.2},
        VectorCase{"sad_w5_d16_p4_reset_mid_frame", 5, 16, 4, 64, {{40, 12}, {40, 12}, {33, 10}}, 0.1, 0.1, 900},
        VectorCase{"census_c5_w5_d16_p4_stalls", 5, 16, 4, 64, {{40, 12}, {40, 12}}, 0.0, 0.3, -1, 5},
        VectorCase{"lr1_w5_d16_p16_gaps", 5, 16, 16, 64, {{40, 12}, {40, 12}}, 0.2, 0.0, -1, 0, 1},
        VectorCase{"median_w5_d16_p4_stalls", 5, 16, 4, 64, {{40, 12}, {40, 12}}, 0.0, 0.3, -1, 0,
                   stereo::SadConfig::kOff, true},
        VectorCase{"census_c3_w3_d8_p4_lr0_median_sizes_reset", 3, 8, 4, 64, {{40, 12}, {30, 10}, {40, 12}}, 0.2,
                   0.2, 700, 3, 0, true},
        VectorCase{"lockstep_w5_d16_p16_gaps_stalls", 5, 16, 16, 128, {{40, 12}, {40, 12}}, 0.2, 0.2, -1, 0,
                   stereo::SadConfig::kOff, false, tb::Model::kLockstep},
        // SGM on all four paths (the row memories, the L path's M register at D / P = 2) with census, the check and
        // the median, frames of two sizes, gaps, stalls and a reset: no X from the new registers either.
        VectorCase{"sgm_all_census_c3_w3_d8_p4_lr0_median_sizes_reset", 3, 8, 4, 64, {{30, 12}, {24, 10}, {30, 12}},
                   0.2, 0.2, 700, 3, 0, true, tb::Model::kSystemC, stereo::sgm_path::kAll}),
    [](const ::testing::TestParamInfo<VectorCase>& info) { return std::string(info.param.name); });

// The bench's checks, each seen failing on a copy of a passing export.
class VectorChecks : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!haveIcarus()) GTEST_SKIP() << "iverilog not installed (tools/setup.sh installs it)";
    dir_ = scratchDir();
    recorder_ = exportRun(VectorCase{"w5_d16_p4", 5, 16, 4, 64, {{40, 12}, {40, 12}}, 0.1, 0.2}, dir_);
  }
  void TearDown() override {
    if (!HasFailure() && !dir_.empty()) fs::remove_all(dir_);
  }
  // The first valid beat of the second frame: an index and its expected.hex line.
  std::size_t someValidBeat() const {
    const std::vector<tb::ExpectedBeat>& beats = recorder_.beats();
    for (std::size_t i = 0; i < beats.size(); ++i)
      if (beats[i].frame == 1 && !beats[i].invalid) return i;
    ADD_FAILURE() << "no valid beat in frame 1";
    return 0;
  }
  void setBeats(long long beats) {
    const std::string text = tooltest::readText(dir_ / "tb_stereo_top.v");
    const std::regex line(R"(parameter integer BEATS\s*= \d+;)");
    std::ofstream(dir_ / "tb_stereo_top.v")
        << std::regex_replace(text, line, "parameter integer BEATS        = " + std::to_string(beats) + ";");
  }
  void expectFailure(const std::string& says) {
    const tooltest::ToolRun r = runIcarus(dir_);
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_EQ(r.out.find("PASS"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(says), std::string::npos) << "wanted: " << says << "\ngot: " << r.out;
  }
  fs::path dir_;
  tb::VectorRecorder recorder_;
};

TEST_F(VectorChecks, TamperedBeatNamesIt) {
  ASSERT_FALSE(HasFailure());
  const std::size_t k = someValidBeat();
  const tb::ExpectedBeat& b = recorder_.beats()[k];
  std::vector<std::string> lines = readLines(dir_ / "expected.hex");
  // data sits in hex digits 12 .. 15 (bits 19 .. 4): one more than the golden value.
  char data[5];
  std::snprintf(data, sizeof data, "%04x", static_cast<unsigned>((b.data + 1) & 0xFFFF));
  lines[k].replace(12, 4, data);
  writeLines(dir_ / "expected.hex", lines);
  std::ostringstream says;
  says << "FAIL: beat " << k << " (frame 1, x " << b.x << ", y " << b.y << ") at cycle ";
  expectFailure(says.str());
  std::ostringstream values;
  values << ": expected data " << (b.data + 1) << " invalid 0 sop 0 eop 0, got data " << b.data << " invalid 0";
  expectFailure(values.str());
}

TEST_F(VectorChecks, ExtraBeatIsReported) {
  ASSERT_FALSE(HasFailure());
  const long long beats = static_cast<long long>(recorder_.beats().size());
  std::vector<std::string> lines = readLines(dir_ / "expected.hex");
  lines.pop_back();
  writeLines(dir_ / "expected.hex", lines);
  setBeats(beats - 1);
  expectFailure("FAIL: extra beat " + std::to_string(beats - 1) + " at cycle ");
}

TEST_F(VectorChecks, MissingBeatTimesOut) {
  ASSERT_FALSE(HasFailure());
  const long long beats = static_cast<long long>(recorder_.beats().size());
  std::vector<std::string> lines = readLines(dir_ / "expected.hex");
  lines.push_back(lines.back());
  writeLines(dir_ / "expected.hex", lines);
  setBeats(beats + 1);
  expectFailure("FAIL: timeout: " + std::to_string(beats) + " of " + std::to_string(beats + 1) + " beats after ");
}

TEST_F(VectorChecks, XOnAnOutputIsReported) {
  ASSERT_FALSE(HasFailure());
  // The scratch copy's output register loses its power-up value: disp_data is X until the first beat is loaded.
  edit(dir_ / "hdl" / "disparity_output.v", "reg [ENTRY-1:0]      port_q = {ENTRY{1'b0}};",
       "reg [ENTRY-1:0]      port_q;");
  expectFailure("FAIL: X/Z on output disp_data at cycle 1 ");
}

TEST_F(VectorChecks, XInTheWindowRegistersIsReported) {
  ASSERT_FALSE(HasFailure());
  // Without the window registers' power-up value the first columns' costs are X and the units' sums stay X.
  edit(dir_ / "hdl" / "window_registers.v", "right_q = 0;", "right_q;");
  expectFailure("FAIL: X/Z on output disp_data at cycle ");
}

}  // namespace
