// stereo_dse: sweeps window size, disparity count and parallel SAD units for a frame size, clock and Cyclone II
// device, and answers which designs fit the chip and still meet the frame rate. Every point is the SystemC
// model elaborated with that configuration: cycles from the model's formulas, resources from its blocks'
// estimates; a sample of points is simulated by stereo_tb to check the cycle formulas; with --scene, the golden
// model measures each (window, disparities) pair's accuracy.
// Writes sweep.csv, sweep.md and sweep.png into --out-dir.
// Exit status: 0 done; 1 a simulated point disagreed with the formulas or failed verification; 2 bad usage or
// input (one line on stderr).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <systemc>

#include "generator/scene_generator.hpp"
#include "golden/sad.hpp"
#include "stereo/cli.hpp"
#include "stereo/errors.hpp"
#include "stereo/ground_truth.hpp"
#include "stereo/image_io.hpp"
#include "stereo/metrics.hpp"
#include "stereo/process.hpp"
#include "stereo/scenes.hpp"
#include "sweep.hpp"
#include "sc_tool.hpp"
#include "sweep_report.hpp"

namespace fs = std::filesystem;

namespace {

struct Options {
  std::vector<int> windows{9}, disparities{64}, parallel_units{64};
  int width = 640, height = 480, max_width = 0;
  double clock_mhz = 50.0, target_fps = 50.0;
  std::string device = rtl::Cyclone2::kDefaultDevice;
  std::string scene, out_dir, stereo_tb;
  int sim_points = 2;
  std::optional<double> max_bad1;
};

std::string firstLine(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

std::string defaultStereoTb() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? "stereo_tb" : (self.parent_path() / "stereo_tb").string();
}

// bad1 of the golden model on the scene, once per (window, disparities).
void measureAccuracy(dse::Sweep& sweep, const std::string& scene_dir) {
  const stereo::Scene scene = stereo::openMiddleburyFolder(scene_dir);
  if (scene.gt.empty()) throw stereo::InputError("scene '" + scene_dir + "' has no ground truth");
  const cv::Mat1b left = stereo::loadGray(scene.left);
  const cv::Mat1b right = stereo::loadGray(scene.right);
  const stereo::GroundTruth truth = stereo::loadGroundTruth(scene.gt, scene.gt_scale);
  if (left.size() != right.size() || truth.disparity.size() != left.size())
    throw stereo::InputError("scene '" + scene_dir + "': the images and the ground truth differ in size");
  std::map<std::pair<int, int>, std::optional<double>> cache;
  for (dse::Point& p : sweep.points()) {
    const stereo::SadConfig& sad = p.config.sad;
    const auto key = std::make_pair(sad.window, sad.disparities);
    if (cache.find(key) == cache.end()) {
      std::optional<double> bad1;
      if (left.cols >= sad.minWidth() && left.rows >= sad.minHeight()) {
        const stereo::DisparityMap map = golden::computeSad(left, right, sad);
        bad1 = stereo::evaluate(map.toFloat(), map.valid, truth).bad1;
      }
      cache[key] = bad1;
    }
    p.bad1 = cache[key];
  }
}

// Simulates the sampled points with stereo_tb at the sweep's frame size; returns false when one disagreed with
// the formulas or failed its own verification.
bool checkBySimulation(dse::Sweep& sweep, int count, const std::string& stereo_tb) {
  const std::vector<std::size_t> sample = dse::samplePoints(sweep.points().size(), static_cast<std::size_t>(count));
  if (sample.empty()) return true;
  if (::access(stereo_tb.c_str(), X_OK) != 0)
    throw stereo::InputError("stereo_tb not found at '" + stereo_tb + "' (give --stereo-tb, or --sim-points 0)");
  const stereo::ScratchDir scratch(fs::temp_directory_path(), "stereo_dse_");
  // The cycle count depends on the frame size only; a synthetic pair of that size will do.
  scenegen::Params params;
  params.width = sweep.grid().width;
  params.height = sweep.grid().height;
  params.max_disparity = std::min(40, params.width - 1);
  const scenegen::Scene pair = scenegen::generate(params);
  const fs::path left = scratch.path() / "left.png", right = scratch.path() / "right.png";
  if (!cv::imwrite(left.string(), pair.left) || !cv::imwrite(right.string(), pair.right))
    throw stereo::InputError("cannot write the simulation's input pair in " + scratch.path().string());

  bool all_agree = true;
  for (std::size_t i : sample) {
    dse::Point& p = sweep.points()[i];
    const fs::path report = scratch.path() / (p.label() + ".json");
    const std::vector<std::string> args{"--quiet",
                                        "--left", left.string(),
                                        "--right", right.string(),
                                        "--window", std::to_string(p.config.sad.window),
                                        "--disparities", std::to_string(p.config.sad.disparities),
                                        "--parallel-units", std::to_string(p.config.parallel_units),
                                        "--max-width", std::to_string(p.config.max_width),
                                        "--clock-mhz", std::to_string(sweep.grid().clock_mhz),
                                        "--frames", "2",
                                        "--report", report.string()};
    std::fprintf(stderr, "stereo_dse: simulating %s (%dx%d, 2 frames)\n", p.label().c_str(), params.width,
                 params.height);
    const fs::path out = scratch.path() / "tb_stdout.txt", err = scratch.path() / "tb_stderr.txt";
    // The child's environment: ours, without SystemC's banner.
    const int status = stereo::runProgram(
        {stereo_tb, args, "", out.string(), err.string(), {"SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1"}});
    if (status != 0 && status != 1)
      throw stereo::InputError("stereo_tb failed on " + p.label() + ": " + firstLine(err));
    const nlohmann::json hw = nlohmann::json::parse(std::ifstream(report))["hardware"];
    p.simulated_cycles_per_frame = hw["cycles_per_frame"].get<long long>();
    p.simulated_steady_state_cycles = hw["steady_state_cycles_per_frame"].get<long long>();
    const bool agree = status == 0 && *p.simulated_cycles_per_frame == p.cycles_per_frame &&
                       *p.simulated_steady_state_cycles == p.steady_state_cycles;
    if (!agree)
      std::fprintf(stderr, "stereo_dse: %s: simulated %lld / %lld cycles, formulas %lld / %lld%s\n",
                   p.label().c_str(), *p.simulated_cycles_per_frame, *p.simulated_steady_state_cycles,
                   p.cycles_per_frame, p.steady_state_cycles, status == 1 ? ", verification FAILED" : "");
    all_agree = all_agree && agree;
  }
  return all_agree;
}

int run(const Options& o, const std::string& command) {
  if (o.sim_points < 0) throw stereo::ConfigError("--sim-points must be 0 or more");
  const rtl::Cyclone2Device& device = rtl::Cyclone2::find(o.device);
  dse::Grid grid;
  grid.windows = o.windows;
  grid.disparities = o.disparities;
  grid.parallel_units = o.parallel_units;
  grid.width = o.width;
  grid.height = o.height;
  grid.max_width = o.max_width;
  grid.clock_mhz = o.clock_mhz;
  grid.target_fps = o.target_fps;
  grid.max_bad1 = o.max_bad1;
  if (o.max_bad1 && o.scene.empty()) throw stereo::ConfigError("--max-bad1 needs --scene (bad1 is measured on it)");
  dse::Sweep sweep(grid, device);

  stereo::OutputStage stage(o.out_dir);
  const std::string csv = stage.stage("sweep.csv"), md = stage.stage("sweep.md"), png = stage.stage("sweep.png");
  if (!o.scene.empty()) measureAccuracy(sweep, o.scene);
  const bool agree = checkBySimulation(sweep, o.sim_points, o.stereo_tb.empty() ? defaultStereoTb() : o.stereo_tb);
  sweep.markParetoFront();

  dse::writeCsv(csv, sweep);
  dse::writeMarkdown(md, sweep, dse::ReportContext{o.scene, command});
  dse::writePlot(png, sweep);
  stage.commit();

  std::printf("stereo_dse: %zu points (%zu skipped) on %s -> %s/sweep.{csv,md,png}\n", sweep.points().size(),
              sweep.skipped().size(), device.name.c_str(), o.out_dir.c_str());
  if (const auto best = sweep.cheapestMeetingTarget()) {
    const dse::Point& p = sweep.points()[*best];
    std::printf("  cheapest meeting %.1f fps: %s, %lld LEs (%.1f %%), %.1f fps\n", o.target_fps, p.label().c_str(),
                p.resources.logic_elements, 100.0 * p.fit.le_utilisation, p.fps);
  } else {
    std::printf("  no point meets %.1f fps and fits %s\n", o.target_fps, device.name.c_str());
  }
  return agree ? stereo::kExitOk : stereo::kExitVerificationFailed;
}

}  // namespace

int sc_main(int argc, char* argv[]) {
  Options o;
  CLI::App app{"Design-space sweep of the SAD pipeline: Cyclone II resources and frame rate per configuration.",
               "stereo_dse"};
  stereo::setUpTool(app, "stereo_dse", tb::toolLibraries());
  namespace group = stereo::cli;
  app.add_option("--windows", o.windows, "SAD windows, comma-separated")->delimiter(',')->capture_default_str()
      ->group(group::kMatching);
  app.add_option("--disparities", o.disparities, "disparity counts, comma-separated")
      ->delimiter(',')
      ->capture_default_str()
      ->group(group::kMatching);
  app.add_option("--parallel-units", o.parallel_units, "SAD unit counts P, comma-separated")
      ->delimiter(',')
      ->capture_default_str()
      ->group(group::kHardware);
  app.add_option("--width", o.width, "frame width the cycle budget is computed for")->capture_default_str()
      ->group(group::kInput);
  app.add_option("--height", o.height, "frame height")->capture_default_str()->group(group::kInput);
  app.add_option("--max-width", o.max_width, "line-buffer depth of the designs (default: --width)")
      ->group(group::kHardware);
  app.add_option("--clock-mhz", o.clock_mhz, "FPGA clock")->capture_default_str()->group(group::kHardware);
  app.add_option("--target-fps", o.target_fps, "frame-rate target")->capture_default_str()->group(group::kHardware);
  app.add_option("--device", o.device, "Cyclone II part")->capture_default_str()->group(group::kHardware);
  app.add_option("--scene", o.scene, "scene folder (Middlebury layout) to measure bad1 on with the golden model")
      ->group(group::kInput);
  app.add_option("--max-bad1", o.max_bad1, "accuracy bound for the cheapest point: bad1 fraction, e.g. 0.1")
      ->check(CLI::Range(0.0, 1.0))
      ->group(group::kSweep);
  app.add_option("--out-dir", o.out_dir, "writes sweep.csv, sweep.md, sweep.png")->required()->group(group::kOutput);
  app.add_option("--sim-points", o.sim_points, "points checked by a stereo_tb simulation")->capture_default_str()
      ->group(group::kSweep);
  app.add_option("--stereo-tb", o.stereo_tb, "stereo_tb binary (default: beside stereo_dse)")->group(group::kSweep);
  std::string command = "stereo_dse";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  return stereo::runTool("stereo_dse", app, argc, argv, [&] { return run(o, command); });
}
