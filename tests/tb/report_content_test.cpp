// What report.json and report.html say about a run, without a simulation: the canonical configuration string
// (config.canonical) in both, the model and its lockstep verdict (the first divergence on a failure) on the page,
// the synthesis figures beside the estimate, and tb::synthesisMismatches naming each field in which a stereo_synth
// synth.json differs from the run's design, and cv::StereoSGBM's figures (accuracy.opencv_sgbm) in both.
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cyclone2.hpp"
#include "report.hpp"
#include "report_html.hpp"

namespace {

using nlohmann::json;

stereo::PipelineConfig smallConfig() {
  stereo::PipelineConfig c;
  c.sad.window = 5;
  c.sad.disparities = 16;
  c.parallel_units = 4;
  c.max_width = 512;
  return c;
}

// A run's description and result as the testbench would hand them over: one frame of 64 x 32.
tb::RunDescription run(const stereo::PipelineConfig& c, tb::Model model) {
  tb::RunDescription r;
  r.left = "l.png";
  r.right = "r.png";
  r.width = 64;
  r.height = 32;
  r.options.config = c;
  r.options.model = model;
  return r;
}

tb::SimResult result() {
  tb::SimResult s;
  tb::FrameTiming t;
  t.width = 64;
  t.height = 32;
  t.first_input = 10;
  t.last_input = 2058;
  t.first_output = 100;
  t.last_output = 2200;
  t.latency_min = 80;
  t.latency_max = 90;
  s.timing = {t};
  s.abandoned = {false};
  s.compared_pixels = 64 * 32;
  s.simulated_cycles = 2300;
  return s;
}

std::string page(const json& report) {
  tb::HtmlInputs in;
  in.command_line = "stereo_tb ...";
  in.report = &report;
  in.device = &rtl::Cyclone2::find(rtl::Cyclone2::kDefaultDevice);
  return tb::reportHtml(in);
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(ReportContent, ConfigCanonicalIsTheConfigsStringOnTheJsonAndThePage) {
  stereo::PipelineConfig c = smallConfig();
  c.sad.cost = stereo::CostFunction::kCensus;
  c.sad.lr_check = 1;
  c.sad.median = 3;
  const json r = tb::buildReport(run(c, tb::Model::kSystemC), result(), std::nullopt);
  EXPECT_EQ(r["config"]["canonical"], "sad w5 D16 cost census c5 lr 1 median 3 P4 mw512");
  EXPECT_TRUE(has(page(r), "sad w5 D16 cost census c5 lr 1 median 3 P4 mw512"));
}

// The aggregation's keys beside the other stages' (stereo_golden writes the same), and its part of the canonical string.
TEST(ReportContent, SgmKeysOnTheJson) {
  stereo::PipelineConfig c = smallConfig();
  c.sad.cost = stereo::CostFunction::kCensus;
  c.sad.window = 3;
  c.sad.aggregation = stereo::Aggregation::kSgm;
  c.sad.sgm_paths = stereo::sgm_path::kLeft | stereo::sgm_path::kTopRight;
  c.sad.sgm_p1 = 9;
  c.sad.sgm_p2 = 99;
  const json r = tb::buildReport(run(c, tb::Model::kSystemC), result(), std::nullopt);
  EXPECT_EQ(r["config"]["aggregation"], "sgm");
  EXPECT_EQ(r["config"]["sgm_paths"], "L,TR");
  EXPECT_EQ(r["config"]["sgm_p1"], 9);
  EXPECT_EQ(r["config"]["sgm_p2"], 99);
  EXPECT_EQ(r["config"]["canonical"], "sad w3 D16 cost census c5 sgm L,TR p1 9 p2 99 lr off median off P4 mw512");
  const json box = tb::buildReport(run(smallConfig(), tb::Model::kSystemC), result(), std::nullopt);
  EXPECT_EQ(box["config"]["aggregation"], "box");
}

TEST(ReportContent, ThePageNamesTheModel) {
  EXPECT_TRUE(has(page(tb::buildReport(run(smallConfig(), tb::Model::kSystemC), result(), std::nullopt)),
                  "systemc: the SystemC model"));
  EXPECT_TRUE(has(page(tb::buildReport(run(smallConfig(), tb::Model::kHdl), result(), std::nullopt)),
                  "hdl: the Verilated HDL"));
}

TEST(ReportContent, ThePageShowsTheLockstepVerdictAndTheFirstDivergence) {
  tb::SimResult agree = result();
  agree.lockstep.enabled = true;
  agree.lockstep.compared_cycles = 2300;
  agree.model = tb::Model::kLockstep;
  const std::string pass = page(tb::buildReport(run(smallConfig(), tb::Model::kLockstep), agree, std::nullopt));
  EXPECT_TRUE(has(pass, "lockstep: PASS — 2300 cycles compared")) << pass;
  EXPECT_TRUE(has(pass, "0 divergence(s)"));
  EXPECT_FALSE(has(pass, "the first at cycle"));

  tb::SimResult diverge = agree;
  diverge.lockstep.compared_cycles = 1234;
  diverge.lockstep.divergences = 2;
  diverge.lockstep.first = tb::Divergence{1234, "disp_data", 7, 6};
  const json r = tb::buildReport(run(smallConfig(), tb::Model::kLockstep), diverge, std::nullopt);
  const std::string fail = page(r);
  EXPECT_TRUE(has(fail, "lockstep: FAIL — 1234 cycles compared")) << fail;
  EXPECT_TRUE(has(fail, "2 divergence(s); the first at cycle 1234, port disp_data: systemc 7, hdl 6")) << fail;
  EXPECT_TRUE(has(fail, "FAIL: "));  // the verification line too
}

// A synth.json's config and device as stereo_synth writes them for `c` on `device`.
json synthJson(const stereo::PipelineConfig& c, const std::string& device) {
  return json{{"tool", "stereo_synth"},
              {"config",
               {{"canonical", c.describe()},
                {"window", c.sad.window},
                {"disparities", c.sad.disparities},
                {"parallel_units", c.parallel_units},
                {"max_width", c.max_width},
                {"mode", "sad"},
                {"cost", c.sad.costName()},
                {"census_window", c.sad.census_window},
                {"lr_check", c.sad.lr_check},
                {"median", c.sad.median},
                {"aggregation", c.sad.aggregationName()},
                {"sgm_paths", stereo::sgmPathsName(c.sad.sgm_paths)},
                {"sgm_p1", c.sad.sgm_p1},
                {"sgm_p2", c.sad.sgm_p2}}},
              {"device", {{"name", device}}}};
}

TEST(ReportContent, SynthesisOfTheSameDesignMatches) {
  EXPECT_TRUE(tb::synthesisMismatches(synthJson(smallConfig(), "EP2C35"), smallConfig(), "EP2C35").empty());
  stereo::PipelineConfig c = smallConfig();
  c.sad.cost = stereo::CostFunction::kCensus;
  c.sad.census_window = 7;
  c.sad.lr_check = 0;
  c.sad.median = 3;
  EXPECT_TRUE(tb::synthesisMismatches(synthJson(c, "EP2C35"), c, "EP2C35").empty());
  // The census window of a SAD design is not read by the hardware: it does not count.
  stereo::PipelineConfig sad7 = smallConfig();
  sad7.sad.census_window = 7;
  EXPECT_TRUE(tb::synthesisMismatches(synthJson(sad7, "EP2C35"), smallConfig(), "EP2C35").empty());
}

// Every field that changes the hardware, changed on the run's side alone: exactly that field named, with both values.
TEST(ReportContent, EachDifferingFieldIsNamed) {
  using Edit = std::function<void(stereo::PipelineConfig&)>;
  struct Row {
    Edit edit;
    std::string device;
    std::string named;
  };
  const auto census = [](stereo::PipelineConfig& c) { c.sad.cost = stereo::CostFunction::kCensus; };
  const std::vector<Row> rows = {
      {[](stereo::PipelineConfig& c) { c.mode = stereo::Mode::kOpenCvBm; }, "EP2C35", "mode sad (this run: opencv-bm)"},
      {census, "EP2C35", "cost sad (this run: census)"},
      {[](stereo::PipelineConfig& c) { c.sad.lr_check = 1; }, "EP2C35", "lr-check off (this run: 1)"},
      {[](stereo::PipelineConfig& c) { c.sad.median = 3; }, "EP2C35", "median off (this run: 3)"},
      {[](stereo::PipelineConfig& c) { c.sad.window = 7; }, "EP2C35", "window 5 (this run: 7)"},
      {[](stereo::PipelineConfig& c) { c.sad.disparities = 32; }, "EP2C35", "disparities 16 (this run: 32)"},
      {[](stereo::PipelineConfig& c) { c.parallel_units = 8; }, "EP2C35", "parallel units 4 (this run: 8)"},
      {[](stereo::PipelineConfig& c) { c.max_width = 1024; }, "EP2C35", "max width 512 (this run: 1024)"},
      {[](stereo::PipelineConfig&) {}, "EP2C70", "device EP2C35 (this run: EP2C70)"},
      // A box netlist offered to an SGM run is another design.
      {[](stereo::PipelineConfig& c) { c.sad.aggregation = stereo::Aggregation::kSgm; }, "EP2C35",
       "aggregation box (this run: sgm)"},
      // Nor a hole fill.
      {[](stereo::PipelineConfig& c) { c.sad.hole_fill = true; }, "EP2C35", "hole fill false (this run: true)"},
  };
  const json synth = synthJson(smallConfig(), "EP2C35");
  for (const Row& row : rows) {
    stereo::PipelineConfig c = smallConfig();
    row.edit(c);
    const std::vector<std::string> differ = tb::synthesisMismatches(synth, c, row.device);
    ASSERT_EQ(differ.size(), 1u) << row.named << (differ.empty() ? "" : ": " + differ.front());
    EXPECT_EQ(differ.front(), row.named);
  }
  // The census window, when both are census.
  stereo::PipelineConfig c5 = smallConfig();
  census(c5);
  stereo::PipelineConfig c7 = c5;
  c7.sad.census_window = 7;
  const std::vector<std::string> differ = tb::synthesisMismatches(synthJson(c5, "EP2C35"), c7, "EP2C35");
  ASSERT_EQ(differ.size(), 1u);
  EXPECT_EQ(differ.front(), "census window 5 (this run: 7)");
  // The SGM paths and penalties, when both are SGM (stereo_synth writes them with aggregation sgm).
  stereo::PipelineConfig sgm = smallConfig();
  sgm.sad.aggregation = stereo::Aggregation::kSgm;
  const std::vector<std::pair<void (*)(stereo::PipelineConfig&), std::string>> sgm_rows = {
      {[](stereo::PipelineConfig& s) { s.sad.sgm_paths = stereo::sgm_path::kAll; }, "sgm paths L,T (this run: L,TL,T,TR)"},
      {[](stereo::PipelineConfig& s) { s.sad.sgm_p1 = 5; }, "sgm p1 72 (this run: 5)"},
      {[](stereo::PipelineConfig& s) { s.sad.sgm_p2 = 300; }, "sgm p2 288 (this run: 300)"},
  };
  for (const auto& [edit, named] : sgm_rows) {
    stereo::PipelineConfig other = sgm;
    edit(other);
    const std::vector<std::string> d = tb::synthesisMismatches(synthJson(sgm, "EP2C35"), other, "EP2C35");
    ASSERT_EQ(d.size(), 1u) << named;
    EXPECT_EQ(d.front(), named);
  }
}

// The case: a census + check + median netlist at max width 512 offered to a plain SAD run at 512.
TEST(ReportContent, ANetlistOfAnotherDesignNamesEveryDifference) {
  stereo::PipelineConfig other = smallConfig();
  other.sad.cost = stereo::CostFunction::kCensus;
  other.sad.lr_check = 1;
  other.sad.median = 3;
  const std::vector<std::string> differ =
      tb::synthesisMismatches(synthJson(other, "EP2C35"), smallConfig(), "EP2C35");
  EXPECT_EQ(differ, (std::vector<std::string>{"cost census (this run: sad)", "lr-check 1 (this run: off)",
                                              "median 3 (this run: off)"}));
  // A synth.json without a config names every field as missing rather than passing.
  EXPECT_FALSE(tb::synthesisMismatches(json{{"tool", "stereo_synth"}}, smallConfig(), "EP2C35").empty());
}

TEST(ReportContent, ThePageShowsTheSynthesisFiguresBesideTheEstimate) {
  json r = tb::buildReport(run(smallConfig(), tb::Model::kSystemC), result(), std::nullopt);
  r["hardware"]["synthesis"] = {{"file", "out/synth.json"}, {"device", "EP2C35"},
                                {"logic_elements", 4321}, {"logic_elements_packed", 4000},
                                {"flip_flops", 1500}, {"m4k_blocks", 6},
                                {"fmax_mhz", 87.4}, {"ratio_to_estimate", 1.02},
                                {"le_utilisation", 0.13}, {"fits", true}};
  const std::string html = page(r);
  EXPECT_TRUE(has(html, "4000 .. 4321 LEs, 1500 registers, 6 M4K blocks, Fmax ~87 MHz")) << html;
  EXPECT_TRUE(has(html, "logic elements (synthesis)"));
  EXPECT_TRUE(has(html, "fits; 1.020 x the estimate"));
}

TEST(ReportContent, StereoSgbmFiguresOnTheJsonAndThePage) {
  tb::Accuracy acc;
  acc.model.bad1 = 0.25;
  acc.model.region_pixels = 2048;
  acc.opencv_bm = stereo::Metrics{};
  acc.opencv_bm_params = "numDisparities=16 (StereoBM)";
  stereo::Metrics sgbm;
  sgbm.bad1 = 0.0625;
  sgbm.region_pixels = 2048;
  sgbm.evaluated_pixels = 1600;
  sgbm.coverage = 1600.0 / 2048;
  acc.opencv_sgbm = sgbm;
  acc.opencv_sgbm_params = "numDisparities=16 blockSize=5 (StereoSGBM)";
  acc.opencv_sgbm_seconds = 0.0123;
  const json r = tb::buildReport(run(smallConfig(), tb::Model::kSystemC), result(), acc);
  ASSERT_TRUE(r["accuracy"].contains("opencv_sgbm"));
  EXPECT_EQ(r["accuracy"]["opencv_sgbm"]["bad1"], 0.0625);
  EXPECT_EQ(r["accuracy"]["opencv_sgbm"]["evaluated_pixels"], 1600);
  EXPECT_EQ(r["accuracy"]["opencv_sgbm"]["params"], acc.opencv_sgbm_params);
  EXPECT_EQ(r["accuracy"]["opencv_sgbm"]["seconds"], 0.0123);
  const std::string html = page(r);
  EXPECT_TRUE(has(html, "<th>cv::StereoSGBM</th><td>0.00 %</td><td>6.25 %")) << html;  // bad 0.5, bad 1
  EXPECT_TRUE(has(html, "cv::StereoSGBM: " + acc.opencv_sgbm_params));
  EXPECT_TRUE(has(html, "<dt>cv::StereoSGBM</dt><dd>0.0123 s</dd>"));

  // Without ground truth StereoSGBM does not run: no key, and the timing line says so.
  acc.opencv_sgbm.reset();
  const json without = tb::buildReport(run(smallConfig(), tb::Model::kSystemC), result(), acc);
  EXPECT_FALSE(without["accuracy"].contains("opencv_sgbm"));
  const std::string plain = page(tb::buildReport(run(smallConfig(), tb::Model::kSystemC), result(), std::nullopt));
  EXPECT_FALSE(has(plain, "cv::StereoSGBM: "));
  EXPECT_TRUE(has(plain, "<dt>cv::StereoSGBM</dt><dd>not run</dd>")) << plain;
}

}  // namespace
