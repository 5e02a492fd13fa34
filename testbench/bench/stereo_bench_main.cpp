// stereo_bench: the simulation-speed benchmark. In one process it times the golden model, cv::StereoBM and
// cv::StereoSGBM on a frame (medians over --repeats runs) and then streams the same frame once through the
// cycle-accurate SystemC model, so the simulator's speed is reported beside three baselines measured under the same load.
// Every figure is taken twice: wall-clock time, and the process's CPU time, which leaves out the time other
// programs held the core (the machine is shared; on a quiet machine the two agree).
// It asserts nothing about speed: exit 0 when the simulation matched the golden model, 1 when it did not,
// 2 for bad usage or a missing scene (one line on stderr).
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <systemc>

#include "generator/scene_generator.hpp"
#include "golden/opencv_bm.hpp"
#include "golden/opencv_sgbm.hpp"
#include "golden/sad.hpp"
#include "stereo/cli.hpp"
#include "stereo/output_paths.hpp"
#include "stereo/errors.hpp"
#include "stereo/image_io.hpp"
#include "stereo/matching_options.hpp"
#include "stereo/scenes.hpp"
#include "hdl_timing.hpp"
#include "sc_tool.hpp"
#include "testbench.hpp"

namespace {

struct Options {
  std::string scene = "synthetic640";
  int window = 9;
  int disparities = 64;
  int parallel_units = 0;  // 0 = disparities (fully parallel), as in stereo_tb
  int repeats = 5;
  std::string json;
  bool hdl = false;  // also time the Verilated HDL on the same frame (hdl_timing.hpp)
  stereo::MatchingOptions stages;  // --cost, --census-window, --lr-check, --median, --aggregation, --sgm-*
};

struct BenchScene {
  std::string name;
  cv::Mat1b left, right;
};

// The 640 x 480 frame: the project's generator with fixed parameters, so every run sees the same pixels.
BenchScene syntheticScene() {
  scenegen::Params params;
  params.width = 640;
  params.height = 480;
  params.seed = 1;
  params.max_disparity = 40;
  const scenegen::Scene scene = scenegen::generate(params);
  return {"synthetic640", scene.left, scene.right};
}

BenchScene middleburyScene(const std::string& name) {
  const std::optional<std::string> dir = stereo::findSharedMiddlebury();
  if (!dir)
    throw stereo::InputError("scene '" + name + "' needs ../shared/middlebury (or $STEREO_MIDDLEBURY_DIR): not found");
  for (const stereo::Scene& s : stereo::readSceneIndex(*dir + "/scenes.tsv"))
    if (s.name == name) return {name, stereo::loadGray(s.left), stereo::loadGray(s.right)};
  throw stereo::InputError("scene '" + name + "' is not listed in " + *dir + "/scenes.tsv");
}

BenchScene loadScene(const std::string& scene) {
  if (scene == "synthetic640") return syntheticScene();
  if (scene == "teddy") return middleburyScene("teddy");
  const stereo::Scene folder = stereo::openMiddleburyFolder(scene);
  return {scene, stereo::loadGray(folder.left), stereo::loadGray(folder.right)};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// CPU time of the whole process (all threads; the baselines and the simulation run on one).
double cpuSeconds() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// One baseline's runs: the wall time each run reports, and the process's CPU time around the whole run.
struct Baseline {
  std::vector<double> wall, cpu;
};

// `repeats` runs of run(i), which returns the wall seconds to record for run i.
template <typename Run>
Baseline timeRuns(int repeats, Run run) {
  Baseline b;
  for (int i = 0; i < repeats; ++i) {
    const double c0 = cpuSeconds();
    const double wall = run(i);
    b.cpu.push_back(cpuSeconds() - c0);
    b.wall.push_back(wall);
  }
  return b;
}

int run(const Options& o) {
  stereo::checkOutputPaths({{"--report", o.json, stereo::OutputPath::Kind::kFile}});
  if (o.repeats < 1) throw stereo::ConfigError("--repeats must be at least 1");
  stereo::PipelineConfig config;
  config.sad.window = o.window;
  config.sad.disparities = o.disparities;
  config.parallel_units = o.parallel_units == 0 ? o.disparities : o.parallel_units;
  o.stages.checkGiven(false);
  o.stages.applyTo(config.sad);
  config.validate();

  const BenchScene scene = loadScene(o.scene);
  if (scene.left.size() != scene.right.size())
    throw stereo::InputError("scene '" + o.scene + "': left and right images differ in size");
  config.max_width = std::max(config.max_width, scene.left.cols);
  config.validateFrame(scene.left.cols, scene.left.rows);

  // Check the JSON destination before the long part of the run.
  std::optional<stereo::OutputStage> stage;
  std::string json_tmp;
  if (!o.json.empty()) {
    stage.emplace(".");
    json_tmp = stage->stage(o.json);
  }

  // Baselines first, each the median of o.repeats runs; the first golden map is the scoreboard's reference.
  // StereoBM's wall time is its own (compute() alone); its CPU time covers the whole runStereoBM call.
  stereo::DisparityMap expected;
  const Baseline golden_runs = timeRuns(o.repeats, [&](int i) {
    const auto t0 = std::chrono::steady_clock::now();
    stereo::DisparityMap map = golden::computeSad(scene.left, scene.right, config.sad);
    const double seconds = secondsSince(t0);
    if (i == 0) expected = std::move(map);
    return seconds;
  });
  const golden::BmParams bm = golden::BmParams::fromSad(config.sad);
  const Baseline bm_runs =
      timeRuns(o.repeats, [&](int) { return golden::runStereoBM(scene.left, scene.right, bm).seconds; });
  // cv::StereoSGBM with the runner's defaults (MODE_SGBM, blockSize 5): the library an SGM configuration is compared
  // with, timed for every configuration so the SGM rows and the box rows share a baseline.
  const golden::SgbmParams sgbm = golden::SgbmParams::fromSad(config.sad);
  const Baseline sgbm_runs =
      timeRuns(o.repeats, [&](int) { return golden::runStereoSGBM(scene.left, scene.right, sgbm).seconds; });
  const double golden_s = median(golden_runs.wall), golden_cpu_s = median(golden_runs.cpu);
  const double bm_s = median(bm_runs.wall), bm_cpu_s = median(bm_runs.cpu);
  const double sgbm_s = median(sgbm_runs.wall), sgbm_cpu_s = median(sgbm_runs.cpu);

  // --hdl: the Verilated HDL on the same frame, in a child process, before this process elaborates anything.
  std::optional<bench::HdlTiming> hdl;
  if (o.hdl) hdl = bench::timeHdl(config, {tb::Frame{scene.left, scene.right, expected}});

  // One simulation: SystemC elaborates once per process.
  tb::SimOptions sim_options;
  sim_options.config = config;
  sim_options.progress = nullptr;
  const auto s0 = std::chrono::steady_clock::now();
  const double c0 = cpuSeconds();
  const tb::SimResult sim = tb::runSimulation(sim_options, {tb::Frame{scene.left, scene.right, expected}});
  // The CPU timer spans the whole call (elaboration and result assembly too), so its rate errs low.
  const double sim_cpu_s = cpuSeconds() - c0;
  const double sim_total_s = secondsSince(s0);
  const double cycles_per_s = sim.wall_seconds > 0.0 ? sim.simulated_cycles / sim.wall_seconds : 0.0;
  const double cycles_per_cpu_s = sim_cpu_s > 0.0 ? sim.simulated_cycles / sim_cpu_s : 0.0;

  nlohmann::json report;
  report["scene"] = scene.name;
  report["width"] = scene.left.cols;
  report["height"] = scene.left.rows;
  report["window"] = config.sad.window;
  report["disparities"] = config.sad.disparities;
  report["parallel_units"] = config.parallel_units;
  report["canonical"] = config.describe();
  report["repeats"] = o.repeats;
  report["simulation"] = {{"passed", sim.passed()},
                          {"simulated_cycles", sim.simulated_cycles},
                          {"cycles_per_frame", sim.cyclesPerFrame()},
                          {"wall_seconds", sim.wall_seconds},
                          {"total_seconds", sim_total_s},
                          {"cycles_per_second", cycles_per_s},
                          {"cpu_seconds", sim_cpu_s},
                          {"cycles_per_cpu_second", cycles_per_cpu_s}};
  report["golden"] = {{"median_seconds", golden_s},
                      {"runs_seconds", golden_runs.wall},
                      {"median_cpu_seconds", golden_cpu_s},
                      {"runs_cpu_seconds", golden_runs.cpu}};
  report["opencv_bm"] = {{"median_seconds", bm_s},
                         {"runs_seconds", bm_runs.wall},
                         {"median_cpu_seconds", bm_cpu_s},
                         {"runs_cpu_seconds", bm_runs.cpu},
                         {"params", bm.describe()}};
  report["opencv_sgbm"] = {{"median_seconds", sgbm_s},
                           {"runs_seconds", sgbm_runs.wall},
                           {"median_cpu_seconds", sgbm_cpu_s},
                           {"runs_cpu_seconds", sgbm_runs.cpu},
                           {"params", sgbm.describe()}};
  report["ratios"] = {{"sim_over_golden", sim.wall_seconds / golden_s},
                      {"sim_over_opencv_sgbm", sim.wall_seconds / sgbm_s},
                      {"sim_cpu_over_opencv_sgbm_cpu", sim_cpu_s / sgbm_cpu_s},
                      {"sim_over_opencv_bm", sim.wall_seconds / bm_s},
                      {"sim_cpu_over_golden_cpu", sim_cpu_s / golden_cpu_s},
                      {"sim_cpu_over_opencv_bm_cpu", sim_cpu_s / bm_cpu_s}};

  std::printf("stereo_bench: %s %dx%d %s: sim %s, %lld cycles in %.3f s = %.0f cycles/s "
              "(CPU time %.3f s = %.0f cycles/s); golden %.4f s, StereoBM %.4f s, StereoSGBM %.4f s (medians of %d); "
              "sim/golden %.1fx, sim/StereoBM %.1fx, sim/StereoSGBM %.1fx\n",
              scene.name.c_str(), scene.left.cols, scene.left.rows, config.describe().c_str(), sim.passed() ? "PASS" : "FAIL", sim.simulated_cycles, sim.wall_seconds,
              cycles_per_s, sim_cpu_s, cycles_per_cpu_s, golden_s, bm_s, sgbm_s, o.repeats, sim.wall_seconds / golden_s,
              sim.wall_seconds / bm_s, sim.wall_seconds / sgbm_s);
  if (hdl) {
    const double hdl_rate = hdl->wall_seconds > 0.0 ? hdl->simulated_cycles / hdl->wall_seconds : 0.0;
    const double hdl_cpu_rate = hdl->cpu_seconds > 0.0 ? hdl->simulated_cycles / hdl->cpu_seconds : 0.0;
    report["hdl"] = {{"passed", hdl->passed},
                     {"simulated_cycles", hdl->simulated_cycles},
                     {"wall_seconds", hdl->wall_seconds},
                     {"cycles_per_second", hdl_rate},
                     {"cpu_seconds", hdl->cpu_seconds},
                     {"cycles_per_cpu_second", hdl_cpu_rate},
                     {"build_seconds", hdl->build_seconds}};
    report["ratios"]["hdl_over_sim"] = hdl->wall_seconds / sim.wall_seconds;
    report["ratios"]["hdl_cpu_over_sim_cpu"] = hdl->cpu_seconds / sim_cpu_s;
    char built[64] = "";
    if (hdl->build_seconds > 0.0) std::snprintf(built, sizeof built, ", plugin built in %.1f s", hdl->build_seconds);
    std::printf("stereo_bench: HDL (Verilated hdl/stereo_top.v) %s, %lld cycles in %.3f s = %.0f cycles/s (CPU time "
                "%.3f s = %.0f cycles/s); HDL/SystemC wall %.2fx%s\n",
                hdl->passed ? "PASS" : "FAIL", hdl->simulated_cycles, hdl->wall_seconds, hdl_rate, hdl->cpu_seconds,
                hdl_cpu_rate, hdl->wall_seconds / sim.wall_seconds, built);
  }
  if (stage) {
    std::ofstream(json_tmp) << report.dump(2) << '\n';
    stage->commit();
  }
  return sim.passed() && (!hdl || hdl->passed) ? stereo::kExitOk : stereo::kExitVerificationFailed;
}

}  // namespace

int sc_main(int argc, char* argv[]) {
  Options o;
  CLI::App app{"Simulation-speed benchmark: SystemC model vs golden model vs cv::StereoBM and cv::StereoSGBM on one frame.",
               "stereo_bench"};
  stereo::setUpTool(app, "stereo_bench", tb::toolLibraries());
  namespace group = stereo::cli;
  app.add_option("--scene", o.scene, "synthetic640, teddy, or a Middlebury-layout scene folder")
      ->capture_default_str()
      ->group(group::kInput);
  app.add_option("--window", o.window, "matching window, odd, 3..31 (1..31 with --aggregation sgm)")->capture_default_str()->group(group::kMatching);
  app.add_option("--disparities", o.disparities, "disparity levels, 1..256")->capture_default_str()
      ->group(group::kMatching);
  app.add_option("--parallel-units", o.parallel_units, "SAD units P, divides disparities (default: disparities)")
      ->group(group::kHardware);
  app.add_option("--repeats", o.repeats, "runs of each baseline (their median is reported)")->capture_default_str()
      ->group(group::kBenchmark);
  stereo::addMatchingOptions(app, o.stages);
  app.add_option("--report,--json", o.json, "writes every figure to this JSON file")->group(group::kOutput);
  app.add_flag("--hdl", o.hdl, "also time the Verilated Verilog twin (hdl/) on the same frame (built on first use)")
      ->group(group::kBenchmark);
  return stereo::runTool("stereo_bench", app, argc, argv, [&] { return run(o); });
}
