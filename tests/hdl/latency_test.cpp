// Each Verilog block's LATENCY localparam (hdl/stereo_latency.vh) against its SystemC block's kLatency, read from
// the elaborated design by Icarus Verilog (a probe module prints them through hierarchical names), in a
// configuration that elaborates every block, at P < D and at P = D; a tampered latency header is seen failing.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "census_transform.hpp"
#include "disparity_output.hpp"
#include "frame_controller.hpp"
#include "line_buffer.hpp"
#include "lr_check.hpp"
#include "median_filter.hpp"
#include "sad_array.hpp"
#include "sgm_aggregation.hpp"
#include "stereo/config.hpp"
#include "stereo/process.hpp"
#include "wta_tree.hpp"

namespace {

namespace fs = std::filesystem;

std::string onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && ::access((dir + "/" + program).c_str(), X_OK) == 0) return dir + "/" + program;
  return "";
}

struct Scratch : stereo::ScratchDir {
  Scratch() : stereo::ScratchDir(fs::temp_directory_path(), "stereo_hdl_latency_") {}
};

// Every block of stereo_top: census, SGM (all four paths), the check and the median on, at w 3, c 3, D 8 and the
// given P.
stereo::PipelineConfig configuration(int units) {
  stereo::PipelineConfig c;
  c.sad.window = 3;
  c.sad.disparities = 8;
  c.parallel_units = units;
  c.max_width = 64;
  c.sad.cost = stereo::CostFunction::kCensus;
  c.sad.census_window = 3;
  c.sad.lr_check = 1;
  c.sad.median = 3;
  c.sad.aggregation = stereo::Aggregation::kSgm;
  c.sad.sgm_paths = stereo::sgm_path::kAll;
  c.validate();
  return c;
}

// The blocks' LATENCY localparams (and stereo_top's PIPELINE_LATENCY) of the design in hdl_dir at `config`,
// by name; empty with the reason in `error` when Icarus fails.
std::map<std::string, int> hdlLatencies(const fs::path& hdl_dir, const stereo::PipelineConfig& config,
                                        const fs::path& dir, std::string& error) {
  std::ofstream(dir / "probe.v")
      << "module latency_probe;\n"
      << "  stereo_top #(.WINDOW(" << config.sad.window << "), .DISPARITIES(" << config.sad.disparities
      << "), .PARALLEL_UNITS(" << config.parallel_units << "), .MAX_WIDTH(" << config.max_width
      << "), .COST(1), .CENSUS_WINDOW(" << config.sad.census_window << "), .LR_CHECK(" << config.sad.lr_check
      << "), .MEDIAN(" << config.sad.median << "), .AGGREGATION(1), .SGM_PATHS(" << config.sad.sgm_paths
      << ")) dut ();\n"
      << "  initial begin\n"
      << "    $display(\"frame_controller %0d\", dut.u_controller.LATENCY);\n"
      << "    $display(\"census_transform %0d\", dut.g_census.u_left_census.LATENCY);\n"
      << "    $display(\"line_buffer %0d\", dut.u_left_lines.LATENCY);\n"
      << "    $display(\"sad_array %0d\", dut.u_sad_array.LATENCY);\n"
      << "    $display(\"sgm_aggregation %0d\", dut.g_sgm.u_sgm.LATENCY);\n"
      << "    $display(\"wta_tree %0d\", dut.u_wta.LATENCY);\n"
      << "    $display(\"lr_check %0d\", dut.g_delayed.g_lr.u_lr_check.LATENCY);\n"
      << "    $display(\"median_filter %0d\", dut.g_delayed.g_median.u_median.LATENCY);\n"
      << "    $display(\"disparity_output %0d\", dut.u_output.LATENCY);\n"
      << "    $display(\"pipeline %0d\", dut.PIPELINE_LATENCY);\n"
      << "  end\n"
      << "endmodule\n";
  const std::string iverilog = onPath("iverilog"), vvp = onPath("vvp");
  const int compiled = stereo::runProgram(
      {iverilog,
       {"-g2005", "-I" + hdl_dir.string(), "-c", (hdl_dir / "files.f").string(), "-s", "latency_probe", "-o",
        (dir / "probe.vvp").string(), (dir / "probe.v").string()},
       hdl_dir.string(), (dir / "compile.log").string(), "", {}});
  std::map<std::string, int> latencies;
  if (compiled != 0) {
    std::ifstream log(dir / "compile.log");
    std::getline(log, error);
    return latencies;
  }
  stereo::runProgram({vvp, {"-n", (dir / "probe.vvp").string()}, dir.string(), (dir / "run.log").string(), "", {}});
  std::ifstream out(dir / "run.log");
  for (std::string name; out >> name;) {
    int value = -1;
    if (out >> value) latencies[name] = value;
  }
  return latencies;
}

fs::path hdlDir() { return fs::path(STEREO_TEST_SOURCE_DIR) / "hdl"; }

class HdlLatency : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    if (onPath("iverilog").empty() || onPath("vvp").empty()) GTEST_SKIP() << "iverilog not installed (tools/setup.sh)";
  }
  Scratch scratch_;
};

TEST_P(HdlLatency, EachBlockMatchesItsSystemCBlock) {
  const stereo::PipelineConfig config = configuration(GetParam());
  std::string error;
  const std::map<std::string, int> hdl = hdlLatencies(hdlDir(), config, scratch_.path(), error);
  ASSERT_EQ(hdl.size(), 10U) << error;
  EXPECT_EQ(hdl.at("frame_controller"), rtl::FrameController::kLatency);
  EXPECT_EQ(hdl.at("census_transform"), rtl::CensusTransform::kLatency);
  EXPECT_EQ(hdl.at("line_buffer"), rtl::LineBuffer::kLatency);
  EXPECT_EQ(hdl.at("sad_array"), rtl::SadArray::kLatency);
  EXPECT_EQ(hdl.at("sgm_aggregation"), rtl::SgmAggregation::latency(config));
  EXPECT_EQ(hdl.at("wta_tree"), rtl::WtaTree::latency(config));
  EXPECT_EQ(hdl.at("lr_check"), rtl::LrCheck::kLatency);
  EXPECT_EQ(hdl.at("median_filter"), rtl::MedianFilter::kLatency);
  EXPECT_EQ(hdl.at("disparity_output"), rtl::DisparityOutput::kLatency);
  // stereo_top's sum is the blocks' sum.
  int sum = 0;
  for (const auto& [name, value] : hdl)
    if (name != "pipeline") sum += value;
  EXPECT_EQ(hdl.at("pipeline"), sum);
}

INSTANTIATE_TEST_SUITE_P(Units, HdlLatency, ::testing::Values(4, 8), [](const auto& info) {
  return "p" + std::to_string(info.param);
});

TEST_F(HdlLatency, TamperedLatencyHeaderIsSeen) {
  // A copy of hdl/ whose line buffer claims 3 cycles: the probe reads 3, not rtl::LineBuffer::kLatency.
  const fs::path copy = scratch_.path() / "hdl";
  fs::copy(hdlDir(), copy, fs::copy_options::recursive);
  const fs::path header = copy / "stereo_latency.vh";
  std::ifstream in(header);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string from = "`define STEREO_LINE_BUFFER_LATENCY 2";
  ASSERT_NE(s.find(from), std::string::npos);
  s.replace(s.find(from), from.size(), "`define STEREO_LINE_BUFFER_LATENCY 3");
  std::ofstream(header) << s;
  std::string error;
  const std::map<std::string, int> hdl = hdlLatencies(copy, configuration(4), scratch_.path(), error);
  ASSERT_EQ(hdl.size(), 10U) << error;
  EXPECT_EQ(hdl.at("line_buffer"), 3);
  EXPECT_NE(hdl.at("line_buffer"), rtl::LineBuffer::kLatency);
}

}  // namespace
