// stereo_tb --model: lockstep from the command line writes the lockstep keys and a VCD with the HDL's ports;
// bad combinations exit 2 with one line on stderr and leave nothing behind.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "../support/tool_run.hpp"
#include "stereo/pfm.hpp"

namespace {

namespace fs = std::filesystem;

class HdlCli : public ::testing::Test {
 protected:
  void SetUp() override {
    binary_ = tooltest::toolPath("stereo_tb");
    ASSERT_TRUE(fs::exists(binary_)) << "stereo_tb not found through STEREO_BIN_DIR";
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::temp_directory_path() / ("stereo_hdl_cli_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    cv::Mat1b left(23, 67);
    cv::randu(left, 0, 255);
    cv::Mat1b right(23, 67, std::uint8_t{0});
    left.colRange(3, 67).copyTo(right.colRange(0, 64));
    left_ = (dir_ / "l.png").string();
    right_ = (dir_ / "r.png").string();
    ASSERT_TRUE(cv::imwrite(left_, left));
    ASSERT_TRUE(cv::imwrite(right_, right));
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::vector<std::string> small(std::vector<std::string> extra) const {
    std::vector<std::string> a{"--left", left_, "--right", right_, "--window", "5", "--disparities", "16",
                               "--max-width", "128", "--frames", "2"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
  void expectRejected(const tooltest::ToolRun& r, const std::string& says) const {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(tooltest::countLines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out"));
  }

  fs::path binary_, dir_;
  std::string left_, right_;
};

TEST_F(HdlCli, LockstepReportAndVcd) {
  const fs::path out = dir_ / "out";
  const tooltest::ToolRun r =
      tooltest::runTool(binary_, small({"--model", "lockstep", "--out-dir", out.string(), "--vcd",
                                        (dir_ / "trace.vcd").string(), "--input-gap-prob", "0.2", "--quiet"}),
                        dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(tooltest::readText(out / "report.json"));
  EXPECT_EQ(j["config"]["model"], "lockstep");
  const auto& l = j["verification"]["lockstep"];
  EXPECT_GT(l["compared_cycles"].get<long long>(), 2 * 67 * 23);
  EXPECT_EQ(l["compared_cycles"].get<long long>(), j["simulation"]["simulated_cycles"].get<long long>());
  EXPECT_EQ(l["divergences"].get<long long>(), 0);
  EXPECT_TRUE(l["first_divergence"].is_null());
  EXPECT_EQ(j["verification"]["golden_mismatches"].get<long long>(), 0);
  // report.html gives the same verdict as report.json and stdout.
  const std::string html = tooltest::readText(out / "report.html");
  EXPECT_NE(html.find("lockstep: PASS — " + std::to_string(l["compared_cycles"].get<long long>()) +
                      " cycles compared"),
            std::string::npos);
  EXPECT_NE(html.find("0 divergence(s)"), std::string::npos);
  // The HDL's ports sit in a scope "hdl" beside the SystemC model's "dut".
  const std::string vcd = tooltest::readText(dir_ / "trace.vcd");
  const std::size_t scope = vcd.find("$scope module hdl $end");
  ASSERT_NE(scope, std::string::npos);
  const std::string hdl_scope = vcd.substr(scope, vcd.find("$upscope", scope) - scope);
  for (const char* port : {"disp_data", "disp_valid", "left_ready", "right_ready", "status_code", "left_data"})
    EXPECT_NE(hdl_scope.find(std::string(" ") + port + " "), std::string::npos) << port;
  EXPECT_NE(vcd.find("$scope module dut $end"), std::string::npos);
}

// --lr-check reaches the Verilog twin: on a pair with an occlusion (the right half moved farther than the left),
// --model hdl reports the same accuracy.lr_rejected as --model systemc, and the check rejects something. Same
// configuration as the lockstep suite's lr1_w5_d16_p16 case (no extra Verilator build).
TEST_F(HdlCli, CheckRejectedFractionAsSystemc) {
  cv::Mat1b left(23, 67);
  cv::randu(left, 0, 255);
  cv::Mat1b right(23, 67, std::uint8_t{0});
  cv::Mat1f truth(23, 67, 3.0f);
  for (int y = 0; y < 23; ++y)
    for (int x = 0; x < 67; ++x) {
      const int d = x < 30 ? 3 : 9;
      if (x + d < 67) right(y, x) = left(y, x + d);
    }
  const std::string r_path = (dir_ / "r_occluded.png").string();
  const std::string gt = (dir_ / "gt.pfm").string();
  ASSERT_TRUE(cv::imwrite(r_path, right));
  stereo::writePfm(gt, truth);
  double rejected[2] = {-1.0, -1.0};
  int i = 0;
  for (const char* model : {"hdl", "systemc"}) {
    const fs::path out = dir_ / (std::string("out_") + model);
    const tooltest::ToolRun r = tooltest::runTool(
        binary_, {"--left", left_, "--right", r_path, "--gt", gt, "--window", "5", "--disparities", "16",
                  "--max-width", "128", "--frames", "1", "--lr-check", "1", "--model", model, "--out-dir",
                  out.string(), "--quiet"},
        dir_);
    ASSERT_EQ(r.status, 0) << model << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(tooltest::readText(out / "report.json"));
    EXPECT_EQ(j["config"]["model"], model);
    EXPECT_EQ(j["config"]["lr_check"], 1);
    EXPECT_EQ(j["verification"]["golden_mismatches"].get<long long>(), 0);
    rejected[i++] = j["accuracy"]["lr_rejected"].get<double>();
  }
  EXPECT_EQ(rejected[0], rejected[1]);
  EXPECT_GT(rejected[0], 0.0);
}

TEST_F(HdlCli, SystemcIsTheDefaultModel) {
  const fs::path out = dir_ / "out";
  const tooltest::ToolRun r = tooltest::runTool(binary_, small({"--out-dir", out.string(), "--quiet"}), dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(tooltest::readText(out / "report.json"));
  EXPECT_EQ(j["config"]["model"], "systemc");
  EXPECT_FALSE(j["verification"].contains("lockstep"));
}

TEST_F(HdlCli, OpenCvModeIsNotInTheHdlYet) {
  expectRejected(tooltest::runTool(binary_, small({"--model", "hdl", "--mode", "opencv-bm", "--out-dir",
                                                   (dir_ / "out").string()}),
                                   dir_),
                 "not in the HDL yet");
  expectRejected(tooltest::runTool(binary_, small({"--model", "lockstep", "--mode", "opencv-bm", "--out-dir",
                                                   (dir_ / "out").string()}),
                                   dir_),
                 "not in the HDL yet");
  // The SystemC model's left-right check of the OpenCV mode does not change that.
  expectRejected(tooltest::runTool(binary_, small({"--model", "hdl", "--mode", "opencv-bm", "--disp12-max-diff", "1",
                                                   "--out-dir", (dir_ / "out").string()}),
                                   dir_),
                 "not in the HDL yet");
}

// SGM in the twin from the command line: --model hdl and lockstep pass at the L path's configuration of the
// lockstep suite (its Verilator build), lockstep with 0 divergences over every cycle; a window of 1 (SGM's
// pixel-cost case, which the twin's line buffers do not take) is refused before any build, with one line, by the
// HDL models and by --export-vectors.
TEST_F(HdlCli, SgmRunsInTheHdl) {
  const std::vector<std::string> sgm{"--left", left_, "--right", right_, "--window", "5", "--disparities", "8",
                                     "--max-width", "128", "--frames", "2", "--aggregation", "sgm", "--sgm-paths", "L"};
  for (const char* model : {"hdl", "lockstep"}) {
    const fs::path out = dir_ / (std::string("run_") + model);
    std::vector<std::string> args = sgm;
    args.insert(args.end(), {"--model", model, "--out-dir", out.string(), "--quiet"});
    const tooltest::ToolRun r = tooltest::runTool(binary_, args, dir_);
    ASSERT_EQ(r.status, 0) << model << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(tooltest::readText(out / "report.json"));
    EXPECT_EQ(j["config"]["aggregation"], "sgm");
    EXPECT_EQ(j["verification"]["golden_mismatches"].get<long long>(), 0);
    if (std::string(model) == "lockstep") {
      EXPECT_EQ(j["verification"]["lockstep"]["divergences"].get<long long>(), 0);
      EXPECT_EQ(j["verification"]["lockstep"]["compared_cycles"].get<long long>(),
                j["simulation"]["simulated_cycles"].get<long long>());
    }
  }
  expectRejected(tooltest::runTool(binary_, {"--left", left_, "--right", right_, "--window", "1", "--disparities", "16",
                                             "--max-width", "128", "--aggregation", "sgm", "--model", "hdl",
                                             "--out-dir", (dir_ / "out").string()},
                                   dir_),
                 "the Verilog twin's window is 3..31");
  expectRejected(tooltest::runTool(binary_, {"--left", left_, "--right", right_, "--window", "1", "--disparities", "16",
                                             "--max-width", "128", "--aggregation", "sgm", "--export-vectors",
                                             (dir_ / "vectors").string(), "--out-dir", (dir_ / "out").string()},
                                   dir_),
                 "the Verilog twin's window is 3..31");
  EXPECT_FALSE(fs::exists(dir_ / "vectors"));
}

// --export-vectors from the Verilated twin alone: the folder holds the bench, its vectors and the design, and its
// run_icarus.sh passes (same configuration as LockstepReportAndVcd: no extra Verilator build).
TEST_F(HdlCli, ExportedVectorsOfTheHdlPassUnderIcarus) {
  if (std::system("command -v iverilog >/dev/null 2>&1") != 0) GTEST_SKIP() << "iverilog not installed";
  const fs::path vec = dir_ / "vectors";
  const tooltest::ToolRun r = tooltest::runTool(
      binary_, small({"--model", "hdl", "--export-vectors", vec.string(), "--output-stall-prob", "0.2", "--quiet"}),
      dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"tb_stereo_top.v", "stimulus.hex", "expected.hex", "files.f", "hdl/stereo_top.v"})
    EXPECT_TRUE(fs::exists(vec / f)) << f;
  const std::string bench = tooltest::readText(vec / "tb_stereo_top.v");
  EXPECT_NE(bench.find("parameter integer DISPARITIES    = 16;"), std::string::npos);
  EXPECT_NE(bench.find("parameter integer BEATS        = " + std::to_string(2 * 67 * 23) + ";"), std::string::npos);
  const tooltest::ToolRun icarus = tooltest::runTool(vec / "run_icarus.sh", {}, dir_);
  EXPECT_EQ(icarus.status, 0) << icarus.out << icarus.err;
  EXPECT_NE(icarus.out.find("PASS: tb_stereo_top: " + std::to_string(2 * 67 * 23) + " beats as expected"),
            std::string::npos)
      << icarus.out;
}

// An export folder that cannot be made is refused before the run, with one line naming it.
TEST_F(HdlCli, ExportVectorsToAnUnwritableFolder) {
  const std::string bad = left_ + "/vectors";  // below a regular file
  const tooltest::ToolRun r = tooltest::runTool(binary_, small({"--export-vectors", bad, "--out-dir",
                                                                (dir_ / "out").string()}),
                                                dir_);
  expectRejected(r, "--export-vectors");
  EXPECT_NE(r.err.find(bad), std::string::npos) << r.err;
  expectRejected(tooltest::runTool(binary_, small({"--mode", "opencv-bm", "--export-vectors",
                                                   (dir_ / "vectors").string(), "--out-dir",
                                                   (dir_ / "out").string()}),
                                   dir_),
                 "no OpenCV mode");
  EXPECT_FALSE(fs::exists(dir_ / "vectors"));
}

TEST_F(HdlCli, UnknownModel) {
  expectRejected(tooltest::runTool(binary_, small({"--model", "rtl", "--out-dir", (dir_ / "out").string()}), dir_),
                 "--model");
}

TEST_F(HdlCli, WithoutVerilatorExitsTwoWithTheReason) {
  ::setenv("STEREO_VERILATOR", (dir_ / "no-such-verilator").c_str(), 1);
  const tooltest::ToolRun r =
      tooltest::runTool(binary_, small({"--model", "hdl", "--out-dir", (dir_ / "out").string()}), dir_);
  ::unsetenv("STEREO_VERILATOR");
  expectRejected(r, "verilator");
}

// --model hdl traces the Verilated model's ports alone: a waveform option asking for more gets a warning saying
// so (and the VCD holds the hdl ports and no block of the SystemC model).
TEST_F(HdlCli, HdlVcdWarnsThatItHoldsThePortsOnly) {
  const tooltest::ToolRun r = tooltest::runTool(
      binary_, small({"--model", "hdl", "--vcd", (dir_ / "hdl.vcd").string(), "--vcd-signals", "blocks", "--quiet"}),
      dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("traces the Verilated model's ports only"), std::string::npos) << r.err;
  const std::string vcd = tooltest::readText(dir_ / "hdl.vcd");
  EXPECT_NE(vcd.find("$scope module hdl $end"), std::string::npos);
  EXPECT_EQ(vcd.find("$scope module controller $end"), std::string::npos);
}

// A failed assertion of the RTL (hdl/stereo_assert.vh) ends the run with exit status 1, its instance and rule on
// stdout (Verilator's assertion line) and the verdict on stderr, instead of a crash or a hang: a copy of hdl/ whose
// output stage pops beats the sink did not take (so disp_* change while disp_valid && !disp_ready), under
// --model hdl with output stalls. The broken copy has a cache key of its own (the key hashes the sources).
TEST_F(HdlCli, FailedAssertionExitsOneWithItsRule) {
  const char* source = std::getenv("STEREO_SOURCE_DIR");
  ASSERT_NE(source, nullptr);
  const fs::path hdl = dir_ / "hdl";
  fs::copy(fs::path(source) / "hdl", hdl, fs::copy_options::recursive);
  std::string text = tooltest::readText(hdl / "disparity_output.v");
  const std::string pattern = "wire       popped   = valid_q && disp_ready_i;";
  const std::size_t at = text.find(pattern);
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(text.find(pattern, at + 1), std::string::npos);
  text.replace(at, pattern.size(), "wire       popped   = valid_q;");
  std::ofstream(hdl / "disparity_output.v", std::ios::binary) << text;
  ::setenv("STEREO_HDL_DIR", hdl.c_str(), 1);
  const tooltest::ToolRun r = tooltest::runTool(
      binary_, small({"--model", "hdl", "--output-stall-prob", "0.5", "--out-dir", (dir_ / "out").string()}), dir_);
  ::unsetenv("STEREO_HDL_DIR");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("stereo assertion failed in "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("u_output: Avalon-ST: disp_"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("verification failed"), std::string::npos) << r.err;
}

// The hole fill runs in the SystemC model only: --model hdl/lockstep and --export-vectors refuse it before any build.
TEST_F(HdlCli, HoleFillIsNotInTheHdl) {
  for (const char* model : {"hdl", "lockstep"})
    expectRejected(tooltest::runTool(binary_, small({"--model", model, "--hole-fill", "--out-dir",
                                                     (dir_ / "out").string()}),
                                     dir_),
                   "the Verilog twin has no hole fill");
  expectRejected(tooltest::runTool(binary_, small({"--hole-fill", "--export-vectors", (dir_ / "vectors").string(),
                                                   "--out-dir", (dir_ / "out").string()}),
                                   dir_),
                 "the Verilog twin has no hole fill");
  EXPECT_FALSE(fs::exists(dir_ / "vectors"));
}

}  // namespace

