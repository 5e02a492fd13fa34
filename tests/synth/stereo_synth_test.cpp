// stereo_synth on the Verilog twin: bad input, a missing Yosys, and a small configuration whose netlist checks
// the resource estimator's tolerance and whose flip-flop count an independent Yosys run confirms.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "../support/tool_run.hpp"
#include "hdl_file_list.hpp"
#include "stereo/config.hpp"
#include "synth_support.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path stereoSynth() { return tooltest::toolPath("stereo_synth"); }

bool noFilesIn(const fs::path& dir) { return !fs::exists(dir) || fs::is_empty(dir); }

TEST(StereoSynthCli, BadConfigurationExitsTwoWithOneLineAndNoFiles) {
  synthtest::Scratch scratch;
  const fs::path out = scratch.path() / "out";
  // P must divide D.
  const tooltest::ToolRun r = tooltest::runTool(
      stereoSynth(), {"--window", "5", "--disparities", "16", "--parallel-units", "3", "--out-dir", out.string()},
      scratch.path());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(tooltest::countLines(r.err.substr(r.err.find("stereo_synth:"))), 1) << r.err;
  EXPECT_TRUE(noFilesIn(out));
}

// The left-right check and median options take only what hdl/'s LR_CHECK and MEDIAN elaborate.
TEST(StereoSynthCli, BadCheckOrMedianExitsTwoNamingIt) {
  synthtest::Scratch scratch;
  const fs::path out = scratch.path() / "out";
  for (const std::vector<std::string>& bad : {std::vector<std::string>{"--lr-check", "-3"}, {"--median", "5"}}) {
    std::vector<std::string> args{"--out-dir", out.string()};
    args.insert(args.end(), bad.begin(), bad.end());
    const tooltest::ToolRun r = tooltest::runTool(stereoSynth(), args, scratch.path());
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(tooltest::countLines(r.err.substr(r.err.find("stereo_synth:"))), 1) << r.err;
    EXPECT_NE(r.err.find(bad[0]), std::string::npos) << r.err;
    EXPECT_TRUE(noFilesIn(out));
  }
}

TEST(StereoSynthCli, UnknownDeviceExitsTwo) {
  synthtest::Scratch scratch;
  const tooltest::ToolRun r = tooltest::runTool(
      stereoSynth(), {"--device", "EP2C99", "--out-dir", (scratch.path() / "out").string()}, scratch.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("EP2C99"), std::string::npos) << r.err;
}

TEST(StereoSynthCli, MissingYosysExitsTwoSayingSo) {
  synthtest::Scratch scratch;
  const fs::path out = scratch.path() / "out";
  const tooltest::ToolRun r = tooltest::runTool(
      stereoSynth(), {"--yosys", (scratch.path() / "no-yosys").string(), "--out-dir", out.string()},
      scratch.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("yosys not found"), std::string::npos) << r.err;
  EXPECT_TRUE(noFilesIn(out));
}

// The independent count: Yosys' generic front end only (no techmaps, no LUT mapping), flip-flop bits read off
// the word-level register cells, plus the memories that cannot be M4K (asynchronous read, or under 16 words).
long long independentFlipFlops(const std::string& yosys, const fs::path& dir, const std::vector<std::string>& sources,
                               const std::vector<std::pair<std::string, long long>>& params) {
  std::string script;
  for (const std::string& f : sources)
    script += "read_verilog -sv -I" + (synthtest::sourceDir() / "hdl").string() + " " + f + "\n";
  script += "hierarchy -top stereo_top";
  for (const auto& [name, value] : params) script += " -chparam " + name + " " + std::to_string(value);
  script += "\nproc\nopt -full\nmemory -nomap\nopt -full\nwrite_json plain.json\n";
  synthtest::runScript(yosys, dir, script);
  const json n = synthtest::readJson(dir / "plain.json");
  static const std::set<std::string> kRegisters{"$dff",  "$dffe",  "$sdff",   "$sdffe",  "$sdffce",
                                                "$adff", "$adffe", "$aldff",  "$aldffe", "$dffsr",
                                                "$dffsre", "$ff",  "$dlatch", "$adlatch"};
  const auto number = [](const json& v) {
    if (v.is_number()) return v.get<long long>();
    long long x = 0;
    for (char c : v.get<std::string>()) x = 2 * x + (c - '0');
    return x;
  };
  // Per module, then weighted by how often it is instantiated under stereo_top.
  std::map<std::string, long long> own;
  std::map<std::string, std::map<std::string, long long>> children;
  for (auto m = n["modules"].begin(); m != n["modules"].end(); ++m) {
    for (auto c = m.value()["cells"].begin(); c != m.value()["cells"].end(); ++c) {
      const std::string type = c.value()["type"];
      const json& p = c.value()["parameters"];
      if (kRegisters.count(type) != 0) {
        own[m.key()] += number(p["WIDTH"]);
      } else if (type == "$mem_v2") {
        if (number(p["RD_CLK_ENABLE"]) == 0 || number(p["SIZE"]) < 16) own[m.key()] += number(p["SIZE"]) * number(p["WIDTH"]);
      } else if (n["modules"].contains(type)) {
        ++children[m.key()][type];
      }
    }
  }
  const std::function<long long(const std::string&)> total = [&](const std::string& m) {
    long long sum = own[m];
    for (const auto& [child, count] : children[m]) sum += count * total(child);
    return sum;
  };
  return total("stereo_top");
}

std::vector<std::string> hdlSources() { return synth::hdlDesignFiles((synthtest::sourceDir() / "hdl").string()); }

// Tolerances the estimator is calibrated to (docs/architecture.md): each block within 10 %, the total within 5 %.
constexpr double kBlockTolerance = 0.10;
constexpr double kTotalTolerance = 0.05;

// Every module of a stereo_synth report that has an estimate, and the total, against the tolerances (LEs, the
// upper end of the netlist's bracket against the estimate, as synth.json's ratio); returns how many it checked.
int expectEstimateWithinTolerance(const json& s, const std::string& configuration) {
  int checked = 0;
  for (auto m = s["modules"].begin(); m != s["modules"].end(); ++m) {
    if (m.value()["estimate"].is_null() || m.key() == "stereo_top") continue;
    const double ratio = m.value()["ratio"]["logic_elements"];
    EXPECT_NEAR(ratio, 1.0, kBlockTolerance) << configuration << ", " << m.key() << ": synthesis "
                                             << m.value()["logic_elements"] << " LEs, estimate "
                                             << m.value()["estimate"]["logic_elements"];
    ++checked;
  }
  const double total_ratio = s["estimate"]["ratio"]["logic_elements"];
  EXPECT_NEAR(total_ratio, 1.0, kTotalTolerance) << configuration << ": synthesis " << s["total"]["logic_elements"]
                                                 << " LEs, estimate " << s["estimate"]["logic_elements"];
  return checked + 1;
}

// One stereo_synth run of a small configuration, shared by the checks below (one test, so one synthesis): w 5,
// D 16, P 4 (four groups: the time-multiplexed form), lines of the default width (no --max-width: stereo_tb's
// default too, so that the same flags name the same design).
class SmallSynthesis : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    yosys_ = new std::string(synthtest::yosysOrEmpty());
    if (yosys_->empty()) return;
    scratch_ = new synthtest::Scratch;
    const fs::path out = scratch_->path() / "out";
    const tooltest::ToolRun r =
        tooltest::runTool(stereoSynth(), {"--window", "5", "--disparities", "16", "--parallel-units", "4",
                                          "--out-dir", out.string()},
                          scratch_->path());
    status_ = r.status;
    error_ = new std::string(r.err);
    report_ = new json(synthtest::readJson(out / "synth.json"));
  }
  static void TearDownTestSuite() {
    delete report_;
    delete error_;
    delete scratch_;
    delete yosys_;
  }
  void SetUp() override {
    if (yosys_->empty()) GTEST_SKIP() << "yosys not installed (tools/setup.sh)";
    ASSERT_EQ(status_, 0) << *error_;
    ASSERT_TRUE(report_->is_object());
  }
  static fs::path out() { return scratch_->path() / "out"; }
  static const std::vector<std::pair<std::string, long long>>& parameters() {
    static const std::vector<std::pair<std::string, long long>> kParams{
        {"WINDOW", 5}, {"DISPARITIES", 16}, {"PARALLEL_UNITS", 4}, {"MAX_WIDTH", stereo::PipelineConfig{}.max_width}};
    return kParams;
  }

  void checkWritesItsFilesAndConsistentTotals();
  void checkFlipFlopsAgreeWithAnIndependentYosysRun();
  void checkEstimatorIsWithinItsTolerance();
  void checkStereoTbReportsItForItsConfigurationOnly();

  static std::string* yosys_;
  static synthtest::Scratch* scratch_;
  static int status_;
  static std::string* error_;
  static json* report_;
};
std::string* SmallSynthesis::yosys_ = nullptr;
synthtest::Scratch* SmallSynthesis::scratch_ = nullptr;
int SmallSynthesis::status_ = -1;
std::string* SmallSynthesis::error_ = nullptr;
json* SmallSynthesis::report_ = nullptr;

void SmallSynthesis::checkWritesItsFilesAndConsistentTotals() {
  SCOPED_TRACE("WritesItsFilesAndConsistentTotals");
  for (const char* f : {"synth.json", "synth.md", "yosys.log", "netlist.json", "synth.ys", "yosys_stat.txt"})
    EXPECT_TRUE(fs::is_regular_file(out() / f)) << f;
  const json& s = *report_;
  EXPECT_EQ(s["config"]["window"], 5);
  EXPECT_EQ(s["config"]["parallel_units"], 4);
  EXPECT_EQ(s["config"]["max_width"], 1024);  // stereo::PipelineConfig's default, as stereo_tb's
  EXPECT_EQ(s["config"]["canonical"], "sad w5 D16 cost sad lr off median off P4 mw1024");
  EXPECT_TRUE(s["unmapped_cells"].empty());
  const json& t = s["total"];
  EXPECT_GE(t["logic_elements"].get<long long>(), t["logic_elements_packed"].get<long long>());
  EXPECT_EQ(t["logic_elements_packed"].get<long long>(),
            std::max(t["lut_les"].get<long long>() + t["arith_les"].get<long long>(), t["flip_flops"].get<long long>()));
  // Two line buffers of 1024 x (w - 1) x 8 = 32,768 bits, each in 8 M4K blocks (4,096 bits each).
  EXPECT_EQ(t["memory_bits"].get<long long>(), 2 * 1024 * 4 * 8);
  EXPECT_EQ(t["m4k_blocks"].get<long long>(), 2 * 8);
  EXPECT_GT(t["fmax_mhz"].get<double>(), 0.0);
}

void SmallSynthesis::checkFlipFlopsAgreeWithAnIndependentYosysRun() {
  SCOPED_TRACE("FlipFlopsAgreeWithAnIndependentYosysRun");
  // Confirmed by a plain Yosys run that shares no pass after the front end.
  EXPECT_EQ((*report_)["total"]["flip_flops"].get<long long>(),
            independentFlipFlops(*yosys_, scratch_->path(), hdlSources(), parameters()));
}

void SmallSynthesis::checkEstimatorIsWithinItsTolerance() {
  SCOPED_TRACE("EstimatorIsWithinItsTolerance");
  EXPECT_GT(expectEstimateWithinTolerance(*report_, "sad w5 D16 P4"), 1);
}

void SmallSynthesis::checkStereoTbReportsItForItsConfigurationOnly() {
  SCOPED_TRACE("StereoTbReportsItForItsConfigurationOnly");
  const fs::path report = scratch_->path() / "report.json";
  const std::vector<std::string> config{"--window", "5", "--disparities", "16", "--parallel-units", "4",
                                        "--frames", "1", "--synthesis", (out() / "synth.json").string()};
  // The same flags as stereo_synth's, no --max-width on either side: the same design.
  std::vector<std::string> args = config;
  args.insert(args.end(), {"--report", report.string()});
  const tooltest::ToolRun ok = tooltest::runTool(tooltest::toolPath("stereo_tb"), args, scratch_->path());
  ASSERT_EQ(ok.status, 0) << ok.err;
  // The netlist's figures on stdout, beside the estimate.
  const json& t = (*report_)["total"];
  EXPECT_NE(ok.out.find("  synthesis    : " + std::to_string(t["logic_elements_packed"].get<long long>()) + " .. " +
                        std::to_string(t["logic_elements"].get<long long>()) + " LEs, " +
                        std::to_string(t["flip_flops"].get<long long>()) + " registers, " +
                        std::to_string(t["m4k_blocks"].get<long long>()) + " M4K blocks, Fmax ~"),
            std::string::npos)
      << ok.out;
  const json r = synthtest::readJson(report);
  ASSERT_TRUE(r["hardware"].contains("synthesis"));
  EXPECT_EQ(r["hardware"]["synthesis"]["flip_flops"], (*report_)["total"]["flip_flops"]);
  EXPECT_EQ(r["hardware"]["synthesis"]["logic_elements"], (*report_)["total"]["logic_elements"]);
  // Another line width is another design: exit 2, one line, no report.
  const fs::path other = scratch_->path() / "other.json";
  args = config;
  args.insert(args.end(), {"--max-width", "640", "--report", other.string()});
  const tooltest::ToolRun bad = tooltest::runTool(tooltest::toolPath("stereo_tb"), args, scratch_->path());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("is of another design: max width 1024 (this run: 640)"), std::string::npos) << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  EXPECT_FALSE(fs::exists(other));
  // So is another matching cost, check or median: each named.
  args = config;
  args.insert(args.end(), {"--cost", "census", "--median", "3", "--report", other.string()});
  const tooltest::ToolRun census = tooltest::runTool(tooltest::toolPath("stereo_tb"), args, scratch_->path());
  EXPECT_EQ(census.status, 2);
  EXPECT_NE(census.err.find("cost sad (this run: census), median off (this run: 3)"), std::string::npos) << census.err;
  EXPECT_FALSE(fs::exists(other));
}

// Its files and totals; its flip-flops against an independent Yosys run; the estimator within its tolerance;
// stereo_tb --synthesis with it, and refusing it for another configuration.
TEST_F(SmallSynthesis, NetlistEstimateAndReport) {
  checkWritesItsFilesAndConsistentTotals();
  checkFlipFlopsAgreeWithAnIndependentYosysRun();
  checkEstimatorIsWithinItsTolerance();
  checkStereoTbReportsItForItsConfigurationOnly();
}

// A small point of tools/synth_sweep.sh's sweep, in the modes the reference configuration leaves out: census with
// two disparity groups (the Hamming lanes' XOR inside the 2:1 group select's LUT; the census transform's slot
// registers), the left-right check and the median (the controller's delayed output, lr_check, median_filter).
// Every block within its tolerance. Lines of 64 pixels and D = 8 keep it to one short Yosys run.
TEST(SynthesisSweep, CensusWithGroupsCheckAndMedianWithinTolerance) {
  const std::string yosys = synthtest::yosysOrEmpty();
  if (yosys.empty()) GTEST_SKIP() << "yosys not installed (tools/setup.sh)";
  synthtest::Scratch scratch;
  const fs::path out = scratch.path() / "out";
  const tooltest::ToolRun r = tooltest::runTool(
      stereoSynth(),
      {"--cost", "census", "--census-window", "3", "--window", "3", "--disparities", "8", "--parallel-units", "4",
       "--max-width", "64", "--lr-check", "1", "--median", "3", "--out-dir", out.string()},
      scratch.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const json report = synthtest::readJson(out / "synth.json");
  ASSERT_TRUE(report.is_object());
  const std::string configuration = report["config"]["canonical"];
  // The blocks this configuration is for are all there, each with an estimate.
  for (const char* m : {"census_transform", "sad_unit", "frame_controller", "lr_check", "median_filter"})
    EXPECT_TRUE(report["modules"].contains(m) && !report["modules"].at(m).at("estimate").is_null())
        << configuration << ": " << m;
  // Ten blocks with an estimate and the total.
  EXPECT_EQ(expectEstimateWithinTolerance(report, configuration), 11) << configuration;
}

// SGM options take what stereo_tb takes and what the twin elaborates: an unknown path, window 1 (SGM's pixel-cost
// case, not in the twin) and P2 <= P1 exit 2 naming it, no files.
TEST(StereoSynthCli, BadSgmOptionsExitTwoNamingThem) {
  synthtest::Scratch scratch;
  const fs::path out = scratch.path() / "out";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"--aggregation", "sgm", "--sgm-paths", "L,X"}, "X"},
      {{"--aggregation", "sgm", "--window", "1"}, "window"},
      {{"--aggregation", "sgm", "--sgm-p1", "300"}, "sgm-p2"}};
  for (const auto& [bad, named] : cases) {
    std::vector<std::string> args{"--disparities", "16", "--out-dir", out.string()};
    args.insert(args.end(), bad.begin(), bad.end());
    const tooltest::ToolRun r = tooltest::runTool(stereoSynth(), args, scratch.path());
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(tooltest::countLines(r.err.substr(r.err.find("stereo_synth:"))), 1) << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
    EXPECT_TRUE(noFilesIn(out));
  }
}

// A tiny SGM design (w 3, D 4, P 2, 32-pixel lines, paths L and T): the netlist has the aggregation and one path
// unit per path beside their estimates, the T path's row memory in the M4K blocks the estimate packs, the path
// units' flip-flops exactly the estimate's registers, their LEs within the blocks' tolerance; synth.json names the
// aggregation, paths and penalties.
TEST(SgmSynthesis, BlocksBesideTheirEstimates) {
  if (synthtest::yosysOrEmpty().empty()) GTEST_SKIP() << "yosys not installed (tools/setup.sh)";
  synthtest::Scratch scratch;
  const fs::path out = scratch.path() / "out";
  const tooltest::ToolRun r = tooltest::runTool(
      stereoSynth(), {"--window", "3", "--disparities", "4", "--parallel-units", "2", "--max-width", "32",
                      "--aggregation", "sgm", "--sgm-paths", "L,T", "--sgm-p1", "5", "--sgm-p2", "20", "--out-dir",
                      out.string()},
      scratch.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const json s = synthtest::readJson(out / "synth.json");
  EXPECT_EQ(s["config"]["aggregation"], "sgm");
  EXPECT_EQ(s["config"]["sgm_paths"], "L,T");
  EXPECT_EQ(s["config"]["sgm_p1"], 5);
  EXPECT_EQ(s["config"]["sgm_p2"], 20);
  EXPECT_TRUE(s["unmapped_cells"].empty());
  const json& aggregation = s["modules"]["sgm_aggregation"];
  const json& paths = s["modules"]["sgm_path_unit"];
  ASSERT_TRUE(aggregation.is_object());
  ASSERT_TRUE(paths.is_object());
  EXPECT_EQ(aggregation["instances"], 1);
  EXPECT_EQ(paths["instances"], 2);
  ASSERT_FALSE(paths["estimate"].is_null());
  EXPECT_GT(paths["m4k_blocks"].get<long long>(), 0);
  EXPECT_EQ(paths["m4k_blocks"], paths["estimate"]["m4k_blocks"]);
  EXPECT_EQ(paths["flip_flops"], paths["estimate"]["registers"]);
  for (const json* m : {&aggregation, &paths})
    EXPECT_NEAR((*m)["ratio"]["logic_elements"].get<double>(), 1.0, kBlockTolerance) << m->dump();
}

}  // namespace
