// stereo_synth: synthesises the Verilog twin (hdl/) for one configuration with Yosys' carry-aware Cyclone flow
// (hdl/synth/cyclone_le.ys) and sets its counts beside the SystemC model's resource estimate.
// With --quartus-project DIR, writes a Quartus II project of the configuration there (stereo_top.tcl, .sdc).
// Writes into --out-dir: synth.json, synth.md, the Yosys script (synth.ys), log (yosys.log), statistics
// (yosys_stat.txt) and netlist (netlist.json).
// Exit status: 0 done; 2 bad usage or input, or Yosys missing or failing (one line on stderr).

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <systemc>

#include "cyclone2.hpp"
#include "hdl_file_list.hpp"
#include "quartus_project.hpp"
#include "netlist_stats.hpp"
#include "sc_tool.hpp"
#include "stereo/cli.hpp"
#include "stereo/output_paths.hpp"
#include "stereo/errors.hpp"
#include "stereo/process.hpp"
#include "stereo_top.hpp"
#include "synth_report.hpp"
#include "yosys_flow.hpp"

namespace fs = std::filesystem;

namespace {

struct Options {
  // stereo_tb's defaults, so that the same matching flags name the same design: P = D, the line buffers of
  // stereo::PipelineConfig's default width.
  int window = 9, disparities = 64, parallel_units = 0, max_width = stereo::PipelineConfig{}.max_width;
  std::string cost = "sad";  // the Verilog twin's COST parameter (sad or census) and its window
  int census_window = 5;
  int lr_check = stereo::SadConfig::kOff;  // the left-right check's N (LR_CHECK; -1 off) and the median (MEDIAN)
  int median = stereo::SadConfig::kOff;
  // SGM (AGGREGATION, SGM_PATHS, SGM_P1, SGM_P2), stereo_tb's names and defaults.
  std::string aggregation = "box", sgm_paths = stereo::sgmPathsName(stereo::SadConfig::kDefaultSgmPaths);
  int sgm_p1 = stereo::SadConfig::kDefaultSgmP1, sgm_p2 = stereo::SadConfig::kDefaultSgmP2;
  std::string device = rtl::Cyclone2::kDefaultDevice;
  std::string out_dir, yosys, hdl_dir = STEREO_HDL_DIR, quartus_dir;
};

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw stereo::InputError("cannot read " + file.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The configuration's Quartus project (hdl/quartus/stereo_top.tcl with its parameters, and the SDC) in o.quartus_dir.
void writeQuartusProject(const Options& o, const stereo::PipelineConfig& config) {
  const fs::path hdl = fs::absolute(o.hdl_dir).lexically_normal();
  const std::vector<std::string> files = synth::hdlDesignFiles(hdl.string());  // the list must be readable
  const std::vector<std::pair<std::string, long long>> parameters{
      {"WINDOW", o.window},
      {"DISPARITIES", o.disparities},
      {"PARALLEL_UNITS", o.parallel_units},
      {"MAX_WIDTH", o.max_width},
      {"CENSUS_WINDOW", o.census_window},
      {"COST", o.cost == "census" ? 1 : 0},
      {"LR_CHECK", config.sad.lrCheck() ? o.lr_check : -1},
      {"MEDIAN", config.sad.medianFilter() ? stereo::SadConfig::kMedianSize : 0},
      {"AGGREGATION", config.sad.sgm() ? 1 : 0},
      {"SGM_PATHS", static_cast<long long>(config.sad.sgm_paths)},
      {"SGM_P1", config.sad.sgm_p1},
      {"SGM_P2", config.sad.sgm_p2}};
  std::string description = "w " + std::to_string(o.window) + ", D " + std::to_string(o.disparities) + ", P " +
                            std::to_string(o.parallel_units) + ", max width " + std::to_string(o.max_width) + ", " +
                            o.cost;
  if (o.cost == "census") description += " c " + std::to_string(o.census_window);
  if (config.sad.lrCheck()) description += ", check " + std::to_string(o.lr_check);
  if (config.sad.medianFilter()) description += ", median";
  if (config.sad.sgm())
    description += ", sgm " + stereo::sgmPathsName(config.sad.sgm_paths) + " p1 " + std::to_string(config.sad.sgm_p1) +
                   " p2 " + std::to_string(config.sad.sgm_p2);
  const std::string script =
      synth::quartusProjectScript(readText(hdl / "quartus" / "stereo_top.tcl"), hdl.string(), parameters, description);
  const std::string sdc = readText(hdl / "quartus" / "stereo_top.sdc");
  stereo::OutputStage stage(o.quartus_dir);
  {
    std::ofstream t(stage.stage("stereo_top.tcl"));
    t << script;
    std::ofstream c(stage.stage("stereo_top.sdc"));
    c << sdc;
    if (!t || !c) throw stereo::InputError("cannot write the Quartus project in " + o.quartus_dir);
  }
  stage.commit();
  std::printf("stereo_synth: Quartus project for %s (%zu design files) -> %s/stereo_top.tcl; run "
              "quartus_sh -t stereo_top.tcl there\n",
              description.c_str(), files.size(), o.quartus_dir.c_str());
}

std::vector<std::string> verilogSources(const std::string& hdl_dir) {
  std::error_code ec;
  if (!fs::is_regular_file(fs::path(hdl_dir) / "stereo_top.v", ec))
    throw stereo::InputError("no stereo_top.v in the HDL folder '" + hdl_dir + "'");
  return synth::hdlDesignFiles(hdl_dir);
}

int run(const Options& o, const std::string& command) {
  stereo::checkOutputPaths({{"--out-dir", o.out_dir, stereo::OutputPath::Kind::kFolder}});
  stereo::PipelineConfig config;
  config.sad.window = o.window;
  config.sad.disparities = o.disparities;
  config.parallel_units = o.parallel_units == 0 ? o.disparities : o.parallel_units;
  config.max_width = o.max_width;
  if (o.cost == "census") {
    config.sad.cost = stereo::CostFunction::kCensus;
    config.sad.census_window = o.census_window;
  }
  config.sad.lr_check = o.lr_check;
  config.sad.median = o.median;
  if (o.aggregation == "sgm") {
    config.sad.aggregation = stereo::Aggregation::kSgm;
    config.sad.sgm_paths = stereo::parseSgmPaths(o.sgm_paths);
    config.sad.sgm_p1 = o.sgm_p1;
    config.sad.sgm_p2 = o.sgm_p2;
    if (config.sad.window < stereo::Limits::kMinWindow)
      throw stereo::ConfigError("--window: the Verilog twin's window is 3..31 (window 1 is SGM in the SystemC model "
                                "only)");
  }
  config.validate();
  if (o.out_dir.empty() && o.quartus_dir.empty())
    throw stereo::InputError("give --out-dir (synthesis) and/or --quartus-project (a Quartus project)");
  if (!o.quartus_dir.empty()) writeQuartusProject(o, config);
  if (o.out_dir.empty()) return stereo::kExitOk;
  const rtl::Cyclone2Device& device = rtl::Cyclone2::find(o.device);
  const std::string yosys = synth::findYosys(o.yosys);
  const std::vector<std::string> sources = verilogSources(o.hdl_dir);
  const rtl::StereoTop model("estimated", config);
  const rtl::ResourceEstimate estimate = model.estimate();

  stereo::OutputStage stage(o.out_dir);
  const fs::path out = fs::absolute(o.out_dir);
  // Yosys runs in a scratch folder inside the output folder; its files move to their final names on success.
  const stereo::ScratchDir work(out, ".stereo_synth-");
  synth::FlowInput flow;
  flow.sources = sources;
  flow.include_dirs = {fs::absolute(o.hdl_dir).string()};
  flow.top = "stereo_top";
  flow.parameters = {{"WINDOW", o.window},
                     {"DISPARITIES", o.disparities},
                     {"PARALLEL_UNITS", config.parallel_units},
                     {"MAX_WIDTH", o.max_width},
                     {"COST", o.cost == "census" ? 1 : 0},
                     {"CENSUS_WINDOW", o.census_window}};
  // The check and the median only when on (Yosys' -chparam takes no negative value; off is the default).
  if (config.sad.lrCheck()) flow.parameters.push_back({"LR_CHECK", o.lr_check});
  if (config.sad.medianFilter()) flow.parameters.push_back({"MEDIAN", stereo::SadConfig::kMedianSize});
  if (config.sad.sgm()) {
    flow.parameters.push_back({"AGGREGATION", 1});
    flow.parameters.push_back({"SGM_PATHS", static_cast<long long>(config.sad.sgm_paths)});
    flow.parameters.push_back({"SGM_P1", config.sad.sgm_p1});
    flow.parameters.push_back({"SGM_P2", config.sad.sgm_p2});
  }
  flow.synth_dir = fs::absolute(fs::path(o.hdl_dir) / "synth").string();
  flow.netlist = "netlist.json";
  flow.stat = "yosys_stat.txt";
  {
    std::ofstream s(work.path() / "synth.ys");
    s << synth::flowScript(flow);
    if (!s) throw stereo::InputError("cannot write " + (work.path() / "synth.ys").string());
  }
  std::fprintf(stderr, "stereo_synth: running Yosys on %zu files (%s)\n", sources.size(), config.describe().c_str());
  const synth::YosysRun yosys_run = synth::runYosys(yosys, work.path().string(), "synth.ys", "yosys.log");
  if (yosys_run.status != 0)
    throw stereo::InputError("yosys failed (status " + std::to_string(yosys_run.status) + ")" +
                             (yosys_run.error.empty() ? "" : ": " + yosys_run.error));

  std::ifstream netlist_in(work.path() / flow.netlist);
  const nlohmann::json netlist_json = nlohmann::json::parse(netlist_in, nullptr, false);
  if (netlist_json.is_discarded()) throw stereo::InputError("Yosys wrote no readable netlist in " + work.path().string());
  const synth::Netlist netlist(netlist_json, "stereo_top");

  synth::ReportInput in;
  in.config = config;
  in.device = &device;
  in.netlist = &netlist;
  in.estimate = &estimate;
  in.estimate_prefix = model.name();
  in.command = command;
  in.yosys_version = yosys_run.version;
  in.yosys_seconds = yosys_run.seconds;
  in.log_file = (out / "yosys.log").string();
  in.netlist_file = (out / "netlist.json").string();
  in.script_file = (out / "synth.ys").string();
  const nlohmann::json report = synth::buildReport(in);
  if (!report["unmapped_cells"].empty())
    throw stereo::InputError("the netlist has cells the counts do not know: " + report["unmapped_cells"].dump() +
                             " (see the Yosys log)");

  for (const char* name : {"netlist.json", "yosys_stat.txt", "synth.ys", "yosys.log"})
    fs::rename(work.path() / name, stage.stage(name));
  {
    std::ofstream j(stage.stage("synth.json"));
    j << report.dump(2) << "\n";
    std::ofstream m(stage.stage("synth.md"));
    m << synth::markdownReport(report);
    if (!j || !m) throw stereo::InputError("cannot write synth.json / synth.md in " + o.out_dir);
  }
  stage.commit();

  const nlohmann::json& t = report["total"];
  std::printf("stereo_synth: %s, %s: %lld .. %lld LEs (%lld LUT, %lld arithmetic, %lld flip-flops), %lld M4K, "
              "Fmax ~%.0f MHz; estimate %lld LEs (ratio %.3f); %.1f s in Yosys -> %s/synth.{json,md}\n",
              config.describe().c_str(), device.name.c_str(), t["logic_elements_packed"].get<long long>(),
              t["logic_elements"].get<long long>(),
              t["lut_les"].get<long long>(), t["arith_les"].get<long long>(), t["flip_flops"].get<long long>(),
              t["m4k_blocks"].get<long long>(), t["fmax_mhz"].get<double>(),
              report["estimate"]["logic_elements"].get<long long>(),
              report["estimate"]["ratio"]["logic_elements"].get<double>(), yosys_run.seconds, o.out_dir.c_str());
  return stereo::kExitOk;
}

}  // namespace

int sc_main(int argc, char* argv[]) {
  Options o;
  CLI::App app{"Synthesises the Verilog twin with Yosys onto Cyclone II logic elements and compares the counts "
               "with the SystemC model's resource estimate.",
               "stereo_synth"};
  stereo::setUpTool(app, "stereo_synth", tb::toolLibraries());
  namespace group = stereo::cli;
  app.add_option("--window", o.window, "SAD window (odd)")->capture_default_str()->group(group::kMatching);
  app.add_option("--disparities", o.disparities, "disparity count D")->capture_default_str()->group(group::kMatching);
  app.add_option("--cost", o.cost, "matching cost: sad or census (hdl/'s COST parameter)")
      ->check(CLI::IsMember({"sad", "census"}))
      ->capture_default_str()
      ->group(group::kMatching);
  app.add_option("--census-window", o.census_window, "census window c (odd, 3..9), with --cost census")
      ->capture_default_str()
      ->group(group::kMatching);
  app.add_option("--lr-check", o.lr_check, "left-right check: largest |dR - dL| kept, 0..255 (hdl/'s LR_CHECK; "
                                         "default off)")
      ->check(CLI::Range(0, 255))
      ->group(group::kMatching);
  app.add_option("--median", o.median, "3: the 3x3 median after the check (hdl/'s MEDIAN; default off)")
      ->check(CLI::IsMember({3}))
      ->group(group::kMatching);
  app.add_option("--aggregation", o.aggregation, "cost aggregation: box or sgm (hdl/'s AGGREGATION)")
      ->check(CLI::IsMember({"box", "sgm"}))
      ->capture_default_str()
      ->group(group::kMatching);
  app.add_option("--sgm-paths", o.sgm_paths, "SGM paths: a comma-separated subset of L, TL, T, TR, or all (SGM_PATHS)")
      ->capture_default_str()
      ->group(group::kMatching);
  app.add_option("--sgm-p1", o.sgm_p1, "SGM penalty P1 (>= 0; SGM_P1)")->capture_default_str()->group(group::kMatching);
  app.add_option("--sgm-p2", o.sgm_p2, "SGM penalty P2 (P1 < P2 <= 65535; SGM_P2)")
      ->capture_default_str()
      ->group(group::kMatching);
  app.add_option("--parallel-units", o.parallel_units, "SAD units P, divides D (default: D, as stereo_tb)")
      ->group(group::kHardware);
  app.add_option("--max-width", o.max_width, "line-buffer depth: widest line the design accepts")
      ->capture_default_str()
      ->group(group::kHardware);
  app.add_option("--device", o.device, "Cyclone II part for the fit")->capture_default_str()->group(group::kHardware);
  app.add_option("--yosys", o.yosys, "Yosys executable (default: yosys on PATH)")->group(group::kHardware);
  app.add_option("--hdl-dir", o.hdl_dir, "the Verilog twin's folder (stereo_top.v, synth/)")->capture_default_str()
      ->group(group::kInput);
  app.add_option("--out-dir", o.out_dir, "writes synth.json, synth.md, the Yosys log and netlist")
      ->group(group::kOutput);
  app.add_option("--quartus-project", o.quartus_dir,
                 "writes a Quartus II project for this configuration (stereo_top.tcl with its parameters, "
                 "stereo_top.sdc); without --out-dir, no synthesis")
      ->group(group::kOutput);
  std::string command = "stereo_synth";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  return stereo::runTool("stereo_synth", app, argc, argv, [&] { return run(o, command); });
}
