// stereo_dse: sweeps the matching mode and its options, window size, disparity count and parallel SAD units for
// a frame size, clock and Cyclone II device, and answers which design to build: the most accurate one that meets
// the frame rate and fits the chip (or, with --max-bad1, the cheapest accurate enough). Every point is the SystemC
// model elaborated with that configuration: cycles from the model's formulas, resources from its blocks'
// estimates; a sample of points is simulated by stereo_tb to check the cycle formulas; with --scene (one or
// more), the golden model measures each matching configuration's accuracy (mean over the scenes; ranked by dense
// bad1 unless --rank bad1). --jobs runs the accuracy measurements and the simulations in parallel.
// Writes sweep.csv, sweep.md and sweep.png into --out-dir; with --shard K/N only shard_K_of_N.json (one slice of
// the points), which --merge joins into those three files.
// Exit status: 0 done; 1 a simulated point disagreed with the formulas or failed verification; 2 bad usage or
// input (one line on stderr).
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <atomic>
#include <functional>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <systemc>

#include "generator/scene_generator.hpp"
#include "golden/bm.hpp"
#include "golden/opencv_bm.hpp"
#include "golden/sad.hpp"
#include "stereo/cli.hpp"
#include "stereo/output_paths.hpp"
#include "stereo/errors.hpp"
#include "stereo/ground_truth.hpp"
#include "stereo/image_io.hpp"
#include "stereo/metrics.hpp"
#include "stereo/mode_options.hpp"
#include "stereo/process.hpp"
#include "stereo/sanity.hpp"
#include "stereo/warnings.hpp"
#include "stereo/scenes.hpp"
#include "stereo/version.hpp"
#include "sweep.hpp"
#include "sc_tool.hpp"
#include "sweep_report.hpp"

namespace fs = std::filesystem;

namespace {

struct Options {
  std::vector<int> windows{9}, disparities{64}, parallel_units;  // no --parallel-units: P = D (fully parallel)
  std::vector<std::string> modes{stereo::kModeSad};
  // The OpenCV mode's options, each a list (defaults: cv::StereoBM::create()'s, as stereo_tb's).
  std::vector<std::string> prefilters{"xsobel"};
  // The SAD mode's matching stages, lists under stereo_tb's names: -1 = off for --lr-check and --median.
  std::vector<std::string> costs{"sad"};
  std::vector<int> census_windows{5}, lr_checks{stereo::SadConfig::kOff}, medians{stereo::SadConfig::kOff};
  std::vector<int> hole_fills{0};  // 0 = off, 1 = --hole-fill
  // Aggregation: box and/or sgm; with sgm every path set x P1 x P2 (a path set's paths joined by '+': "L+T").
  std::vector<std::string> aggregations{"box"};
  std::vector<std::string> sgm_path_sets{"all"};
  std::vector<int> sgm_p1s{stereo::SadConfig::kDefaultSgmP1}, sgm_p2s{stereo::SadConfig::kDefaultSgmP2};
  std::vector<std::string> sgm_options_given;
  std::vector<int> prefilter_caps{31}, prefilter_sizes{9}, texture_thresholds{10}, uniqueness_ratios{15},
      speckle_window_sizes{0}, speckle_ranges{0};
  int width = 640, height = 480, max_width = stereo::PipelineConfig{}.max_width;
  bool size_given = false;
  std::vector<std::string> opencv_options_given, sad_stage_options_given;  // for the no-effect checks
  bool census_window_given = false;
  double clock_mhz = 50.0, target_fps = 50.0;
  std::string device = rtl::Cyclone2::kDefaultDevice;
  std::vector<std::string> scenes;
  std::string out_dir, stereo_tb;
  int sim_points = 2;
  int jobs = 0;  // 0 = every core
  std::optional<double> max_bad1, min_coverage;
  std::string rank = dse::rankName(dse::Rank::kDense);
  bool disparities_given = false;
  std::string shard;               // "K/N": run the K-th of N slices of the points and write its rows
  std::vector<std::string> merge;  // folders of shard files to join into the usual outputs
  std::vector<std::string> sweep_options_given;  // every option that defines the sweep (none with --merge)
};

// Runs task(0) .. task(n - 1) on `jobs` threads; the first exception is rethrown after all have stopped.
void parallelFor(std::size_t n, int jobs, const std::function<void(std::size_t)>& task) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        task(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = n;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < std::min<int>(jobs, static_cast<int>(n)); ++t) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

// One --sgm-paths item ("L+TL+T", "all") as a path mask; ConfigError naming the option otherwise.
unsigned sgmPathSet(const std::string& item) {
  std::string list = item;
  std::replace(list.begin(), list.end(), '+', ',');
  try {
    return stereo::parseSgmPaths(list);
  } catch (const stereo::ConfigError&) {
    throw stereo::ConfigError("--sgm-paths: '" + item +
                              "' is not a path set (distinct paths of L, TL, T, TR joined by +, or all)");
  }
}

// The SAD mode's variants: every combination of the stage lists (--census-window only with census; the --sgm-*
// lists only with sgm aggregation).
std::vector<stereo::SadConfig> sadVariants(const Options& o) {
  std::vector<stereo::SadConfig> aggregations;
  for (const std::string& a : o.aggregations) {
    stereo::SadConfig s;
    if (a != "sgm") {
      aggregations.push_back(s);
      continue;
    }
    s.aggregation = stereo::Aggregation::kSgm;
    for (const std::string& set : o.sgm_path_sets)
      for (int p1 : o.sgm_p1s)
        for (int p2 : o.sgm_p2s) {
          s.sgm_paths = sgmPathSet(set);
          s.sgm_p1 = p1;
          s.sgm_p2 = p2;
          aggregations.push_back(s);
        }
  }
  std::vector<stereo::SadConfig> variants;
  for (const std::string& cost : o.costs) {
    const bool census = cost == "census";
    const std::vector<int> windows = census ? o.census_windows : std::vector<int>{stereo::SadConfig{}.census_window};
    for (int c : windows)
      for (int lr : o.lr_checks)
        for (int median : o.medians)
          for (int fill : o.hole_fills)
            for (stereo::SadConfig s : aggregations) {
              s.cost = census ? stereo::CostFunction::kCensus : stereo::CostFunction::kSad;
              s.census_window = c;
              s.lr_check = lr;
              s.median = median;
              s.hole_fill = fill != 0;
              variants.push_back(s);
            }
  }
  return variants;
}

// The OpenCV mode's variants: every combination of the option lists.
std::vector<stereo::BmConfig> bmVariants(const Options& o) {
  std::vector<stereo::BmConfig> variants;
  for (const std::string& prefilter : o.prefilters)
    for (int cap : o.prefilter_caps)
      for (int size : o.prefilter_sizes)
        for (int texture : o.texture_thresholds)
          for (int uniqueness : o.uniqueness_ratios)
            for (int speckle_window : o.speckle_window_sizes)
              for (int speckle_range : o.speckle_ranges) {
                stereo::BmConfig bm;
                bm.prefilter = prefilter == "normalized" ? stereo::BmPrefilter::kNormalizedResponse
                                                         : stereo::BmPrefilter::kXSobel;
                bm.prefilter_cap = cap;
                bm.prefilter_size = size;
                bm.texture_threshold = texture;
                bm.uniqueness_ratio = uniqueness;
                bm.speckle_window_size = speckle_window;
                bm.speckle_range = speckle_range;
                variants.push_back(bm);
              }
  return variants;
}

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

struct ScenePair {
  std::string dir;
  stereo::Scene scene;
  cv::Mat1b left, right;
  stereo::GroundTruth truth;
};

ScenePair loadScene(const std::string& dir) {
  const stereo::Scene scene = stereo::openScene(dir);
  if (scene.gt.empty()) throw stereo::InputError("scene '" + dir + "' has no ground truth");
  ScenePair s{dir, scene, stereo::loadGray(scene.left), stereo::loadGray(scene.right),
              stereo::loadGroundTruth(scene.gt, scene.gt_scale)};
  if (s.left.size() != s.right.size() || s.truth.disparity.size() != s.left.size())
    throw stereo::InputError("scene '" + dir + "': the images and the ground truth differ in size");
  return s;
}

// The accuracy of one configuration on one scene (over every known ground-truth pixel) as the design delivers it:
// the SAD golden model, or (the OpenCV mode) cv::StereoBM, which the model equals at every pixel; nullopt when
// the scene is too small for it.
std::optional<stereo::Metrics> accuracyOn(const ScenePair& scene, const stereo::PipelineConfig& config) {
  const stereo::SadConfig& sad = config.sad;
  if (scene.left.cols < sad.minWidth() || scene.left.rows < sad.minHeight()) return std::nullopt;
  if (!config.openCvMode()) {
    const stereo::DisparityMap map = golden::computeSad(scene.left, scene.right, sad);
    return stereo::evaluate(map.toFloat(), map.valid, scene.truth);
  }
  const stereo::BmConfig bm = config.bmConfig();
  try {
    bm.validateFrame(scene.left.cols, scene.left.rows);
  } catch (const stereo::ConfigError&) {
    return std::nullopt;
  }
  const golden::BmResult r = golden::runStereoBM(scene.left, scene.right, golden::toBmParams(bm));
  return stereo::score(r.map, scene.truth).all;
}

// bad1, coverage and dense bad1 of every point: each the mean over the scenes, once per matching configuration
// (mode, options, window, disparities), the configurations x scenes on `jobs` threads; a point too large for one
// scene gets none.
// Only the points in [slice.first, slice.second) are measured (a shard's); the others keep no accuracy.
void measureAccuracy(dse::Sweep& sweep, const std::vector<ScenePair>& scenes, int jobs,
                     std::pair<std::size_t, std::size_t> slice) {
  using Key = std::tuple<bool, int, int, int>;  // OpenCV mode, the mode's variant, window, disparities
  const auto keyOf = [](const dse::Point& p) {
    return Key{p.config.openCvMode(), p.variant, p.config.sad.window, p.config.sad.disparities};
  };
  std::map<Key, std::size_t> first_point;  // a point of each configuration
  for (std::size_t i = slice.first; i < slice.second; ++i) first_point.emplace(keyOf(sweep.points()[i]), i);
  std::vector<Key> keys;
  for (const auto& [key, i] : first_point) keys.push_back(key);
  std::vector<std::optional<stereo::Metrics>> results(keys.size() * scenes.size());
  parallelFor(results.size(), jobs, [&](std::size_t t) {
    const dse::Point& p = sweep.points()[first_point.at(keys[t / scenes.size()])];
    results[t] = accuracyOn(scenes[t % scenes.size()], p.config);
  });
  struct Means {
    double bad1 = 0.0, coverage = 0.0, dense = 0.0;
  };
  std::map<Key, std::optional<Means>> mean;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    Means sum;
    bool all = true;
    for (std::size_t s = 0; s < scenes.size(); ++s) {
      const std::optional<stereo::Metrics>& r = results[k * scenes.size() + s];
      all = all && r.has_value();
      if (!r) continue;
      sum.bad1 += r->bad1;
      sum.coverage += r->coverage;
      // Wrong or without output, over the known pixels: (region - evaluated + bad) / region.
      sum.dense += 1.0 - r->coverage * (1.0 - r->bad1);
    }
    const double n = static_cast<double>(scenes.size());
    mean[keys[k]] = all ? std::optional<Means>(Means{sum.bad1 / n, sum.coverage / n, sum.dense / n}) : std::nullopt;
  }
  for (std::size_t i = slice.first; i < slice.second; ++i) {
    dse::Point& p = sweep.points()[i];
    if (const std::optional<Means>& m = mean.at(keyOf(p))) {
      p.bad1 = m->bad1;
      p.coverage = m->coverage;
      p.bad1_dense = m->dense;
    }
  }
}

// Simulates the sampled points (those of the sample inside `slice`) with stereo_tb at the sweep's frame size;
// agreed[i] says whether point i's simulation agreed with the formulas and passed its own verification.
// Returns false when one did not.
bool checkBySimulation(dse::Sweep& sweep, int count, const std::string& stereo_tb, int jobs,
                       std::pair<std::size_t, std::size_t> slice, std::map<std::size_t, bool>& agreed_at) {
  std::vector<std::size_t> sample;
  for (std::size_t i : dse::samplePoints(sweep.points().size(), static_cast<std::size_t>(count)))
    if (i >= slice.first && i < slice.second) sample.push_back(i);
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

  std::vector<char> agreed(sample.size(), 0);
  std::mutex print_mutex;
  parallelFor(sample.size(), jobs, [&](std::size_t k) {
    dse::Point& p = sweep.points()[sample[k]];
    const fs::path report = scratch.path() / (p.label() + ".json");
    std::vector<std::string> args{"--quiet",
                                        "--left", left.string(),
                                        "--right", right.string(),
                                        "--window", std::to_string(p.config.sad.window),
                                        "--disparities", std::to_string(p.config.sad.disparities),
                                        "--parallel-units", std::to_string(p.config.parallel_units),
                                        "--max-width", std::to_string(p.config.max_width),
                                        "--clock-mhz", std::to_string(sweep.grid().clock_mhz),
                                        "--frames", "2",
                                        "--report", report.string()};
    if (p.config.openCvMode()) {
      const stereo::BmConfig& bm = p.config.bm;
      const std::vector<std::string> mode_args{
          "--mode", stereo::kModeOpenCvBm,
          "--prefilter", bm.prefilter == stereo::BmPrefilter::kNormalizedResponse ? "normalized" : "xsobel",
          "--prefilter-cap", std::to_string(bm.prefilter_cap),
          "--prefilter-size", std::to_string(bm.prefilter_size),
          "--texture-threshold", std::to_string(bm.texture_threshold),
          "--uniqueness-ratio", std::to_string(bm.uniqueness_ratio),
          "--speckle-window-size", std::to_string(bm.speckle_window_size),
          "--speckle-range", std::to_string(bm.speckle_range)};
      args.insert(args.end(), mode_args.begin(), mode_args.end());
    } else {
      const stereo::SadConfig& s = p.config.sad;
      if (s.census())
        args.insert(args.end(), {"--cost", "census", "--census-window", std::to_string(s.census_window)});
      if (s.lrCheck()) args.insert(args.end(), {"--lr-check", std::to_string(s.lr_check)});
      if (s.medianFilter()) args.insert(args.end(), {"--median", std::to_string(s.median)});
      if (s.holeFill()) args.push_back("--hole-fill");
      if (s.sgm())
        args.insert(args.end(), {"--aggregation", "sgm", "--sgm-paths", stereo::sgmPathsName(s.sgm_paths),
                                 "--sgm-p1", std::to_string(s.sgm_p1), "--sgm-p2", std::to_string(s.sgm_p2)});
    }
    {
      const std::lock_guard<std::mutex> lock(print_mutex);
      std::fprintf(stderr, "stereo_dse: simulating %s (%dx%d, 2 frames)\n", p.label().c_str(), params.width,
                   params.height);
    }
    const fs::path out = scratch.path() / (p.label() + "_stdout.txt"), err = scratch.path() / (p.label() + "_stderr.txt");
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
    if (!agree) {
      const std::lock_guard<std::mutex> lock(print_mutex);
      std::fprintf(stderr, "stereo_dse: %s: simulated %lld / %lld cycles, formulas %lld / %lld%s\n",
                   p.label().c_str(), *p.simulated_cycles_per_frame, *p.simulated_steady_state_cycles,
                   p.cycles_per_frame, p.steady_state_cycles, status == 1 ? ", verification FAILED" : "");
    }
    agreed[k] = agree ? 1 : 0;
  });
  for (std::size_t k = 0; k < sample.size(); ++k) agreed_at[sample[k]] = agreed[k] != 0;
  return std::all_of(agreed.begin(), agreed.end(), [](char a) { return a != 0; });
}

// --- Shards: a sweep spread over machines ---------------------------------------------------------------------

constexpr const char* kShardFormat = "stereo_dse shard";
constexpr int kShardFormatVersion = 1;

struct ShardId {
  int index = 0, count = 0;  // 1-based K of N
};

ShardId parseShard(const std::string& text) {
  ShardId id;
  const std::size_t slash = text.find('/');
  const auto number = [](const std::string& t, int& value) {
    if (t.empty() || t.size() > 9 || !std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return false;
    value = std::stoi(t);
    return true;
  };
  if (slash == std::string::npos || !number(text.substr(0, slash), id.index) ||
      !number(text.substr(slash + 1), id.count) || id.count < 1 || id.index < 1 || id.index > id.count)
    throw stereo::InputError("--shard '" + text + "': expected K/N with 1 <= K <= N (e.g. 2/4)");
  return id;
}

std::string shardFileName(const ShardId& id) {
  return "shard_" + std::to_string(id.index) + "_of_" + std::to_string(id.count) + ".json";
}

// The points of shard K of N: the K-th of N contiguous slices of the sweep's order (neighbouring points share a
// matching configuration, so each is measured in one shard, seldom two); together they cover every point once.
std::pair<std::size_t, std::size_t> shardSlice(std::size_t points, const ShardId& id) {
  const auto edge = [&](int k) { return points * static_cast<std::size_t>(k) / static_cast<std::size_t>(id.count); };
  return {edge(id.index - 1), edge(id.index)};
}

// FNV-1a over a file's bytes, as 16 hex digits: the scene's identity in a shard (its folder may be named
// differently on each machine).
std::string fileFingerprint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw stereo::InputError("'" + path + "': cannot read");
  std::uint64_t h = 1469598103934665603ull;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buf[i]);
      h *= 1099511628211ull;
    }
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

// Everything that defines the sweep's points and outputs, resolved (the scene's frame size and D): what a merge
// rebuilds the sweep from, and what two shards must agree on.
nlohmann::json sweepJson(const Options& o, const dse::Grid& grid) {
  nlohmann::json j;
  j["windows"] = o.windows;
  j["disparities"] = grid.disparities;
  j["parallel_units"] = o.parallel_units;
  j["modes"] = o.modes;
  j["costs"] = o.costs;
  j["census_windows"] = o.census_windows;
  j["lr_checks"] = o.lr_checks;
  j["medians"] = o.medians;
  j["hole_fills"] = o.hole_fills;
  j["prefilters"] = o.prefilters;
  j["prefilter_caps"] = o.prefilter_caps;
  j["prefilter_sizes"] = o.prefilter_sizes;
  j["texture_thresholds"] = o.texture_thresholds;
  j["uniqueness_ratios"] = o.uniqueness_ratios;
  j["speckle_window_sizes"] = o.speckle_window_sizes;
  j["speckle_ranges"] = o.speckle_ranges;
  j["width"] = grid.width;
  j["height"] = grid.height;
  j["max_width"] = o.max_width;
  j["clock_mhz"] = o.clock_mhz;
  j["target_fps"] = o.target_fps;
  j["device"] = o.device;
  j["max_bad1"] = o.max_bad1 ? nlohmann::json(*o.max_bad1) : nlohmann::json();
  j["min_coverage"] = o.min_coverage ? nlohmann::json(*o.min_coverage) : nlohmann::json();
  j["rank"] = o.rank;
  j["sim_points"] = o.sim_points;
  return j;
}

// The options a merge rebuilds the sweep with (the inverse of sweepJson; the frame size and D as resolved).
Options optionsFromJson(const nlohmann::json& j, const std::vector<std::string>& scenes) {
  Options o;
  j.at("windows").get_to(o.windows);
  j.at("disparities").get_to(o.disparities);
  j.at("parallel_units").get_to(o.parallel_units);
  j.at("modes").get_to(o.modes);
  j.at("costs").get_to(o.costs);
  j.at("census_windows").get_to(o.census_windows);
  j.at("lr_checks").get_to(o.lr_checks);
  j.at("medians").get_to(o.medians);
  o.hole_fills = j.value("hole_fills", std::vector<int>{0});
  j.at("prefilters").get_to(o.prefilters);
  j.at("prefilter_caps").get_to(o.prefilter_caps);
  j.at("prefilter_sizes").get_to(o.prefilter_sizes);
  j.at("texture_thresholds").get_to(o.texture_thresholds);
  j.at("uniqueness_ratios").get_to(o.uniqueness_ratios);
  j.at("speckle_window_sizes").get_to(o.speckle_window_sizes);
  j.at("speckle_ranges").get_to(o.speckle_ranges);
  j.at("width").get_to(o.width);
  j.at("height").get_to(o.height);
  j.at("max_width").get_to(o.max_width);
  j.at("clock_mhz").get_to(o.clock_mhz);
  j.at("target_fps").get_to(o.target_fps);
  j.at("device").get_to(o.device);
  if (!j.at("max_bad1").is_null()) o.max_bad1 = j.at("max_bad1").get<double>();
  if (!j.at("min_coverage").is_null()) o.min_coverage = j.at("min_coverage").get<double>();
  j.at("rank").get_to(o.rank);
  j.at("sim_points").get_to(o.sim_points);
  o.scenes = scenes;
  o.disparities_given = o.size_given = true;
  return o;
}

nlohmann::json optionalJson(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); }
nlohmann::json optionalJson(const std::optional<long long>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); }

// "--shard 2/3" taken out of the command line a shard ran (so every shard of one sweep names the same command).
std::string withoutShard(const std::string& command, const std::string& shard) {
  std::string c = command;
  for (const std::string& form : {" --shard " + shard, " --shard=" + shard}) {
    const std::size_t at = c.find(form);
    if (at != std::string::npos) c.erase(at, form.size());
  }
  return c;
}

// The grid of a sweep from its options, with the frame size and the disparity counts resolved.
dse::Grid gridOf(const Options& o, int width, int height, const std::vector<int>& disparities) {
  dse::Grid grid;
  grid.windows = o.windows;
  grid.disparities = disparities;
  grid.parallel_units = o.parallel_units;
  grid.modes.clear();
  for (const std::string& m : o.modes)
    grid.modes.push_back(m == stereo::kModeOpenCvBm ? stereo::Mode::kOpenCvBm : stereo::Mode::kSad);
  grid.bm_variants = bmVariants(o);
  grid.sad_variants = sadVariants(o);
  grid.width = width;
  grid.height = height;
  grid.max_width = o.max_width;
  grid.clock_mhz = o.clock_mhz;
  grid.target_fps = o.target_fps;
  grid.max_bad1 = o.max_bad1;
  grid.min_coverage = o.min_coverage;
  grid.rank = o.rank == dse::rankName(dse::Rank::kBad1) ? dse::Rank::kBad1 : dse::Rank::kDense;
  return grid;
}

struct OutputFiles {
  std::string csv, md, png;  // staged paths
};

OutputFiles stageOutputs(stereo::OutputStage& stage) {
  return {stage.stage("sweep.csv"), stage.stage("sweep.md"), stage.stage("sweep.png")};
}

// The front, then sweep.csv, sweep.md and sweep.png of a measured sweep (a whole run's, or a merge's).
void writeOutputs(dse::Sweep& sweep, const OutputFiles& files, const dse::ReportContext& context) {
  sweep.markParetoFront();
  dse::writeCsv(files.csv, sweep);
  dse::writeMarkdown(files.md, sweep, context);
  dse::writePlot(files.png, sweep);
}

void printSummary(const dse::Sweep& sweep, const std::string& out_dir) {
  std::printf("stereo_dse: %zu points (%zu skipped), %dx%d frames, on %s -> %s/sweep.{csv,md,png}\n",
              sweep.points().size(), sweep.skipped().size(), sweep.grid().width, sweep.grid().height,
              sweep.device().name.c_str(), out_dir.c_str());
  std::printf("  %s\n", dse::headline(sweep).c_str());
}

// A shard's file: the resolved sweep, the scenes' identity and the measured rows of its slice.
nlohmann::json shardJson(const Options& o, const dse::Sweep& sweep, const std::vector<ScenePair>& scenes,
                         const ShardId& shard, std::pair<std::size_t, std::size_t> slice,
                         const std::map<std::size_t, bool>& agreed, const std::string& command) {
  nlohmann::json j;
  j["format"] = kShardFormat;
  j["format_version"] = kShardFormatVersion;
  j["version"] = stereo::projectVersion() + " (git " + stereo::gitRevision() + ")";
  j["sweep"] = sweepJson(o, sweep.grid());
  j["scenes"] = nlohmann::json::array();
  for (const ScenePair& sc : scenes)
    j["scenes"].push_back({{"dir", sc.dir},
                           {"left", fileFingerprint(sc.scene.left)},
                           {"right", fileFingerprint(sc.scene.right)},
                           {"gt", fileFingerprint(sc.scene.gt)},
                           {"gt_scale", sc.scene.gt_scale}});
  j["shard"] = {{"index", shard.index}, {"count", shard.count}};
  j["points"] = sweep.points().size();
  j["command"] = withoutShard(command, o.shard);
  j["rows"] = nlohmann::json::array();
  for (std::size_t i = slice.first; i < slice.second; ++i) {
    const dse::Point& p = sweep.points()[i];
    const auto a = agreed.find(i);
    j["rows"].push_back({{"index", i},
                         {"label", p.label()},
                         {"bad1", optionalJson(p.bad1)},
                         {"coverage", optionalJson(p.coverage)},
                         {"bad1_dense", optionalJson(p.bad1_dense)},
                         {"simulated_cycles_per_frame", optionalJson(p.simulated_cycles_per_frame)},
                         {"simulated_steady_state_cycles", optionalJson(p.simulated_steady_state_cycles)},
                         {"simulation_agreed", a == agreed.end() ? nlohmann::json() : nlohmann::json(a->second)}});
  }
  return j;
}

int runMerge(const Options& o, const std::string& command);

int run(const Options& o, const std::string& command) {
  stereo::checkOutputPaths({{"--out-dir", o.out_dir, stereo::OutputPath::Kind::kFolder}});
  if (!o.merge.empty()) return runMerge(o, command);
  const std::optional<ShardId> shard = o.shard.empty() ? std::nullopt : std::optional<ShardId>(parseShard(o.shard));
  if (o.sim_points < 0) throw stereo::ConfigError("--sim-points must be 0 or more");
  if (o.jobs < 0) throw stereo::ConfigError("--jobs must be 0 (every core) or more");
  const auto has = [](const std::vector<std::string>& v, const char* x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  };
  if (!o.opencv_options_given.empty() && !has(o.modes, stereo::kModeOpenCvBm))
    throw stereo::InputError(o.opencv_options_given.front() + " has no effect without opencv-bm in --mode");
  for (int fill : o.hole_fills)
    if (fill != 0 && fill != 1)
      throw stereo::InputError("--hole-fill takes 0 (off) and/or 1 (on), got " + std::to_string(fill));
  if (!o.sad_stage_options_given.empty() && !has(o.modes, stereo::kModeSad))
    throw stereo::InputError(o.sad_stage_options_given.front() + " has no effect without sad in --mode");
  if (o.census_window_given && !has(o.costs, "census"))
    throw stereo::InputError("--census-window has no effect without census in --cost");
  if (!o.sgm_options_given.empty() && !has(o.aggregations, "sgm"))
    throw stereo::InputError(o.sgm_options_given.front() + " has no effect without sgm in --aggregation");
  const int jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const rtl::Cyclone2Device& device = rtl::Cyclone2::find(o.device);
  if (o.max_bad1 && o.scenes.empty()) throw stereo::ConfigError("--max-bad1 needs --scene (bad1 is measured on it)");
  if (o.min_coverage && o.scenes.empty())
    throw stereo::ConfigError("--min-coverage needs --scene (coverage is measured on it)");
  std::vector<ScenePair> scenes;
  for (const std::string& dir : o.scenes) scenes.push_back(loadScene(dir));
  // Without --disparities, the scenes' disparity range as stereo_tb takes it (the largest of them, rounded up to a
  // multiple of 16 and of every P given), else the default.
  std::vector<int> disparities = o.disparities;
  if (!o.disparities_given && !scenes.empty()) {
    int step = 1;
    for (int p : o.parallel_units)
      if (p > 0) step = std::lcm(step, p);
    if (has(o.modes, stereo::kModeOpenCvBm)) step = std::lcm(step, 16);
    int d = 0;
    for (const ScenePair& s : scenes) d = std::max(d, stereo::sceneDisparities(s.scene, step, 0, 256));
    if (d > 0) disparities = {d};
  }
  // Ground truth a swept D cannot reach: the sanity check stereo_tb runs, once per scene and D.
  stereo::Warnings warnings("stereo_dse");
  for (const ScenePair& s : scenes)
    for (int d : disparities) {
      stereo::Warnings found("stereo_dse", nullptr);
      stereo::checkGroundTruthRange(s.truth, d, s.left.cols, found);
      for (const stereo::Warning& w : found.all()) warnings.add(w.id, "scene '" + s.dir + "': " + w.message);
    }
  // The frame the cycle budget is for: the first scene's, unless --width/--height say otherwise.
  const int width = !scenes.empty() && !o.size_given ? scenes.front().left.cols : o.width;
  const int height = !scenes.empty() && !o.size_given ? scenes.front().left.rows : o.height;
  const dse::Grid grid = gridOf(o, width, height, disparities);
  dse::Sweep sweep(grid, device);

  const std::pair<std::size_t, std::size_t> slice =
      shard ? shardSlice(sweep.points().size(), *shard) : std::make_pair(std::size_t{0}, sweep.points().size());
  if (shard && slice.first == slice.second)
    warnings.add("empty_shard", "shard " + std::to_string(shard->index) + "/" + std::to_string(shard->count) +
                                    " holds no point: the sweep has only " + std::to_string(sweep.points().size()) +
                                    " (its file is written, so --merge still finds every shard)");
  stereo::OutputStage stage(o.out_dir);
  const std::string shard_file = shard ? stage.stage(shardFileName(*shard)) : "";
  const OutputFiles files = shard ? OutputFiles{} : stageOutputs(stage);
  if (!scenes.empty()) measureAccuracy(sweep, scenes, jobs, slice);
  std::map<std::size_t, bool> agreed;
  const bool agree = checkBySimulation(sweep, o.sim_points, o.stereo_tb.empty() ? defaultStereoTb() : o.stereo_tb,
                                       jobs, slice, agreed);
  if (!shard) {
    writeOutputs(sweep, files, dse::ReportContext{o.scenes, command, ""});
    stage.commit();
    printSummary(sweep, o.out_dir);
    return agree ? stereo::kExitOk : stereo::kExitVerificationFailed;
  }

  const nlohmann::json j = shardJson(o, sweep, scenes, *shard, slice, agreed, command);
  {
    std::ofstream out(shard_file);
    out << j.dump(1) << '\n';
    if (!out) throw stereo::InputError("cannot write '" + shard_file + "'");
  }
  stage.commit();
  std::printf("stereo_dse: shard %d/%d: points %zu..%zu of %zu (%zu skipped), %dx%d frames, on %s -> %s/%s\n",
              shard->index, shard->count, slice.first + 1, slice.second, sweep.points().size(),
              sweep.skipped().size(), grid.width, grid.height, device.name.c_str(), o.out_dir.c_str(),
              shardFileName(*shard).c_str());
  return agree ? stereo::kExitOk : stereo::kExitVerificationFailed;
}

// One shard_K_of_N.json, parsed.
struct ShardFile {
  std::string path;
  nlohmann::json j;
};

// Every shard_K_of_N.json in the folders, parsed; a folder without one, or a file that is no shard, is bad input.
std::vector<ShardFile> readShards(const std::vector<std::string>& dirs) {
  std::vector<ShardFile> shards;
  for (const std::string& dir : dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw stereo::InputError("--merge '" + dir + "': not a folder");
    std::vector<std::string> found;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("shard_", 0) == 0 && e.path().extension() == ".json" && name.find("_of_") != std::string::npos)
        found.push_back(e.path().string());
    }
    if (found.empty())
      throw stereo::InputError("--merge '" + dir + "': no shard_K_of_N.json (stereo_dse --shard K/N writes one)");
    std::sort(found.begin(), found.end());
    for (const std::string& path : found) {
      ShardFile f{path, {}};
      try {
        f.j = nlohmann::json::parse(std::ifstream(path));
      } catch (const nlohmann::json::exception& e) {
        throw stereo::InputError("'" + path + "': not a stereo_dse shard (" + e.what() + ")");
      }
      if (!f.j.is_object() || f.j.value("format", "") != kShardFormat)
        throw stereo::InputError("'" + path + "': not a stereo_dse shard (no \"format\": \"" + kShardFormat + "\")");
      if (f.j.value("format_version", 0) != kShardFormatVersion)
        throw stereo::InputError("'" + path + "': shard format version " + f.j.value("format_version", nlohmann::json()).dump() +
                                 ", this stereo_dse reads " + std::to_string(kShardFormatVersion));
      shards.push_back(std::move(f));
    }
  }
  return shards;
}

// Checks that the shards are of one sweep (the same resolved options, scenes, N and point count; a different
// stereo_dse version only warns), each given once and none missing; returns N.
int checkShards(const std::vector<ShardFile>& shards) {
  const ShardFile& first = shards.front();
  stereo::Warnings warnings("stereo_dse");
  std::map<int, std::string> by_index;
  int count = 0;
  try {
    count = first.j.at("shard").at("count").get<int>();
    for (const ShardFile& f : shards) {
      const auto differs = [&](const std::string& what, const nlohmann::json& a, const nlohmann::json& b) {
        throw stereo::InputError("'" + f.path + "' is a shard of another sweep than '" + first.path + "': " + what +
                                 " (" + b.dump() + " vs " + a.dump() + ")");
      };
      // "s0 (e4aac9f4 fb9f592e a8bf2076), s1 (...)": the scenes' folders and their files' fingerprints.
      const auto sceneList = [](const nlohmann::json& scenes) {
        std::string list;
        for (const nlohmann::json& sc : scenes)
          list += (list.empty() ? "" : ", ") + sc.value("dir", "?") + " (" + sc.value("left", "").substr(0, 8) + " " +
                  sc.value("right", "").substr(0, 8) + " " + sc.value("gt", "").substr(0, 8) + ")";
        return nlohmann::json(list);
      };
      const nlohmann::json& sweep_a = first.j.at("sweep");
      const nlohmann::json& sweep_b = f.j.at("sweep");
      for (const auto& [key, value] : sweep_a.items())
        if (!sweep_b.contains(key) || sweep_b.at(key) != value)
          differs("its " + key + " differ", value, sweep_b.value(key, nlohmann::json()));
      for (const auto& [key, value] : sweep_b.items())
        if (!sweep_a.contains(key)) differs("its " + key + " differ", nlohmann::json(), value);
      if (f.j.at("scenes") != first.j.at("scenes"))
        differs("its scenes or their files differ", sceneList(first.j.at("scenes")), sceneList(f.j.at("scenes")));
      if (f.j.at("shard").at("count") != first.j.at("shard").at("count"))
        differs("its shard count N differs", first.j.at("shard").at("count"), f.j.at("shard").at("count"));
      if (f.j.at("points") != first.j.at("points"))
        differs("its point count differs", first.j.at("points"), f.j.at("points"));
      if (f.j.value("version", "") != first.j.value("version", ""))
        warnings.add("shard_versions", "'" + f.path + "' was written by stereo_dse " + f.j.value("version", "") + ", '" +
                                           first.path + "' by " + first.j.value("version", ""));
      const int index = f.j.at("shard").at("index").get<int>();
      if (index < 1 || index > count) throw stereo::InputError("'" + f.path + "': shard index " + std::to_string(index) + " is not in 1.." + std::to_string(count));
      const auto [it, inserted] = by_index.emplace(index, f.path);
      if (!inserted)
        throw stereo::InputError("shard " + std::to_string(index) + "/" + std::to_string(count) + " given twice ('" +
                                 it->second + "' and '" + f.path + "')");
    }
  } catch (const nlohmann::json::exception& e) {
    throw stereo::InputError("a shard file lacks a key (" + std::string(e.what()) + ")");
  }
  std::string missing;
  for (int k = 1; k <= count; ++k)
    if (!by_index.count(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(count);
  if (!missing.empty())
    throw stereo::InputError("--merge: shard(s) " + missing + " missing (" + std::to_string(by_index.size()) + " of " +
                             std::to_string(count) + " given)");

  return count;
}

// Joins the shard files of the folders into sweep.csv, sweep.md and sweep.png, as one run of the whole sweep
// would have written them; refuses shards of different sweeps or scenes, a shard twice, a missing one.
int runMerge(const Options& o, const std::string& command) {
  if (!o.sweep_options_given.empty())
    throw stereo::InputError(o.sweep_options_given.front() + " has no effect with --merge (the shards carry the sweep)");
  const std::vector<ShardFile> shards = readShards(o.merge);
  const ShardFile& first = shards.front();
  const int count = checkShards(shards);
  std::vector<std::string> scene_dirs;
  Options rebuilt;
  try {
    for (const nlohmann::json& sc : first.j.at("scenes")) scene_dirs.push_back(sc.at("dir").get<std::string>());
    rebuilt = optionsFromJson(first.j.at("sweep"), scene_dirs);
  } catch (const nlohmann::json::exception& e) {
    throw stereo::InputError("'" + first.path + "': the sweep cannot be read (" + std::string(e.what()) + ")");
  }
  const rtl::Cyclone2Device& device = rtl::Cyclone2::find(rebuilt.device);
  dse::Sweep sweep(gridOf(rebuilt, rebuilt.width, rebuilt.height, rebuilt.disparities), device);
  const std::size_t points = first.j.at("points").is_number_unsigned() ? first.j.at("points").get<std::size_t>() : 0;
  if (sweep.points().size() != points)
    throw stereo::InputError("the shards hold " + std::to_string(points) + " points, the sweep rebuilt from them " +
                             std::to_string(sweep.points().size()) + " (written by another stereo_dse version?)");
  bool agree = true;
  for (const ShardFile& f : shards) try {
    const ShardId id{f.j.at("shard").at("index").get<int>(), count};
    const std::pair<std::size_t, std::size_t> slice = shardSlice(points, id);
    std::vector<char> seen(slice.second - slice.first, 0);
    for (const nlohmann::json& row : f.j.at("rows")) {
      if (!row.at("index").is_number_unsigned())
        throw stereo::InputError("'" + f.path + "': row index " + row.at("index").dump() + " is not a point number");
      const std::size_t i = row.at("index").get<std::size_t>();
      if (i < slice.first || i >= slice.second || seen[i - slice.first])
        throw stereo::InputError("'" + f.path + "': row " + std::to_string(i) + " is not one of shard " +
                                 std::to_string(id.index) + "/" + std::to_string(count) + "'s points, or given twice");
      seen[i - slice.first] = 1;
      dse::Point& p = sweep.points()[i];
      if (row.at("label").get<std::string>() != p.label())
        throw stereo::InputError("'" + f.path + "': point " + std::to_string(i) + " is " + row.at("label").dump() +
                                 ", the rebuilt sweep's " + p.label() + " (written by another stereo_dse version?)");
      const auto real = [&](const char* key) {
        return row.at(key).is_null() ? std::nullopt : std::optional<double>(row.at(key).get<double>());
      };
      const auto integer = [&](const char* key) {
        return row.at(key).is_null() ? std::nullopt : std::optional<long long>(row.at(key).get<long long>());
      };
      p.bad1 = real("bad1");
      p.coverage = real("coverage");
      p.bad1_dense = real("bad1_dense");
      p.simulated_cycles_per_frame = integer("simulated_cycles_per_frame");
      p.simulated_steady_state_cycles = integer("simulated_steady_state_cycles");
      if (!row.at("simulation_agreed").is_null() && !row.at("simulation_agreed").get<bool>()) agree = false;
    }
    if (std::find(seen.begin(), seen.end(), 0) != seen.end())
      throw stereo::InputError("'" + f.path + "': rows of its points are missing");
  } catch (const nlohmann::json::exception& e) {
    throw stereo::InputError("'" + f.path + "': a row is malformed (" + std::string(e.what()) + ")");
  }
  stereo::OutputStage stage(o.out_dir);
  const OutputFiles files = stageOutputs(stage);
  writeOutputs(sweep, files,
               dse::ReportContext{scene_dirs, command, first.j.at("command").get<std::string>()});
  stage.commit();
  printSummary(sweep, o.out_dir);
  return agree ? stereo::kExitOk : stereo::kExitVerificationFailed;
}

}  // namespace

int sc_main(int argc, char* argv[]) {
  Options o;
  CLI::App app{"Design-space sweep of the SAD pipeline: Cyclone II resources and frame rate per configuration.",
               "stereo_dse"};
  // List options take the single options' names (stereo_tb's); the plural --windows is kept as an alias.
  stereo::setUpTool(app, "stereo_dse", tb::toolLibraries());
  namespace group = stereo::cli;
  const auto list = [&](const std::string& names, auto& values, const std::string& help,
                        const char* in_group = group::kMatching) {
    return app.add_option(names, values, help)->delimiter(',')->capture_default_str()->group(in_group);
  };
  list("--window,--windows", o.windows, "SAD windows, comma-separated");
  CLI::Option* disparities =
      list("--disparities", o.disparities, "disparity counts, comma-separated (default: the scenes' range, else 64)");
  list("--parallel-units", o.parallel_units, "SAD unit counts P, comma-separated (default: P = D, fully parallel)",
       group::kHardware);
  list("--mode", o.modes, "matching modes: sad, opencv-bm (comma-separated)")
      ->check(CLI::IsMember({stereo::kModeSad, stereo::kModeOpenCvBm}));
  const std::vector<CLI::Option*> sad_stages{
      list("--cost", o.costs, "sad mode: sad, census (comma-separated)")->check(CLI::IsMember({"sad", "census"})),
      list("--census-window", o.census_windows, "census windows c (with census in --cost)"),
      list("--lr-check", o.lr_checks, "sad mode: left-right check tolerances N (-1 = off)"),
      list("--median", o.medians, "sad mode: median filter, -1 (off) or 3"),
      list("--hole-fill", o.hole_fills, "sad mode: hole fill, 0 (off) and/or 1 (on)"),
      list("--aggregation", o.aggregations, "sad mode: cost aggregation, box and/or sgm (comma-separated)")
          ->check(CLI::IsMember({"box", "sgm"}))};
  const std::vector<CLI::Option*> sgm_options{
      list("--sgm-paths", o.sgm_path_sets,
           "sgm: path sets, comma-separated, the paths of a set joined by + (L, TL, T, TR; e.g. L+T,L+TL+T,all)"),
      list("--sgm-p1", o.sgm_p1s, "sgm: penalties P1 (comma-separated)"),
      list("--sgm-p2", o.sgm_p2s, "sgm: penalties P2 (comma-separated; a pair with P2 <= P1 is skipped)")};
  const std::vector<CLI::Option*> opencv_options{
      list("--prefilter", o.prefilters, "opencv-bm: xsobel, normalized")->check(CLI::IsMember({"xsobel", "normalized"})),
      list("--prefilter-cap", o.prefilter_caps, "opencv-bm: preFilterCap values"),
      list("--prefilter-size", o.prefilter_sizes, "opencv-bm: preFilterSize values (normalized prefilter)"),
      list("--texture-threshold", o.texture_thresholds, "opencv-bm: textureThreshold values"),
      list("--uniqueness-ratio", o.uniqueness_ratios, "opencv-bm: uniquenessRatio values"),
      list("--speckle-window-size", o.speckle_window_sizes, "opencv-bm: speckleWindowSize values"),
      list("--speckle-range", o.speckle_ranges, "opencv-bm: speckleRange values")};
  CLI::Option* width = app.add_option("--width", o.width, "frame width the cycle budget is computed for "
                                                          "(default: the first scene's, else 640)")
                        ->group(group::kInput);
  CLI::Option* height = app.add_option("--height", o.height, "frame height (default: the first scene's, else 480)")
                        ->group(group::kInput);
  app.add_option("--max-width", o.max_width, "line-buffer depth of the designs (stereo_tb's default)")
      ->capture_default_str()
      ->group(group::kHardware);
  app.add_option("--clock-mhz", o.clock_mhz, "FPGA clock")->capture_default_str()->group(group::kHardware);
  app.add_option("--target-fps", o.target_fps, "frame-rate target")->capture_default_str()->group(group::kHardware);
  app.add_option("--device", o.device, "Cyclone II part")->capture_default_str()->group(group::kHardware);
  app.add_option("--scene", o.scenes,
                 "scene folder (Middlebury or KITTI layout) to measure accuracy on with the golden model; several: "
                 "the mean")
      ->take_all()
      ->group(group::kInput);
  app.add_option("--rank", o.rank,
                 "accuracy the pick ranks by: dense (bad1 over every known ground-truth pixel, no output counted as "
                 "wrong) or bad1 (over the pixels with an output only)")
      ->check(CLI::IsMember({dse::rankName(dse::Rank::kDense), dse::rankName(dse::Rank::kBad1)}))
      ->capture_default_str()
      ->group(group::kSweep);
  app.add_option("--max-bad1", o.max_bad1,
                 "choose the cheapest point whose --rank accuracy is at most this fraction (e.g. 0.1) instead of the "
                 "most accurate")
      ->check(CLI::Range(0.0, 1.0))
      ->group(group::kSweep);
  app.add_option("--min-coverage", o.min_coverage,
                 "points with less coverage (fraction of known ground-truth pixels with an output) are not chosen")
      ->check(CLI::Range(0.0, 1.0))
      ->group(group::kSweep);
  app.add_option("--out-dir", o.out_dir,
                 "writes sweep.csv, sweep.md, sweep.png (with --shard K/N: shard_K_of_N.json)")
      ->required()
      ->group(group::kOutput);
  app.add_option("--shard", o.shard,
                 "K/N: run the K-th of N slices of the points and write their rows (join them with --merge)")
      ->group(group::kSweep);
  app.add_option("--merge", o.merge,
                 "folders holding the shard_K_of_N.json of one sweep: join them into sweep.csv, sweep.md, sweep.png")
      ->take_all()
      ->group(group::kSweep);
  app.add_option("--sim-points", o.sim_points, "points checked by a stereo_tb simulation")->capture_default_str()
      ->group(group::kSweep);
  app.add_option("--stereo-tb", o.stereo_tb, "stereo_tb binary (default: beside stereo_dse)")->group(group::kSweep);
  app.add_option("--jobs", o.jobs, "accuracy runs and simulations in parallel (default 0: every core)")
      ->capture_default_str()
      ->group(group::kSweep);
  std::string command = "stereo_dse";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  return stereo::runTool("stereo_dse", app, argc, argv, [&] {
    o.size_given = width->count() > 0 || height->count() > 0;
    o.disparities_given = disparities->count() > 0;
    for (const CLI::Option* opt : app.get_options()) {
      const std::string name = opt->get_name();
      if (opt->count() > 0 && name != "--merge" && name != "--out-dir" && name != "--jobs" && name != "--help" &&
          name != "--version")
        o.sweep_options_given.push_back(name);
    }
    for (const CLI::Option* opt : opencv_options)
      if (opt->count() > 0) o.opencv_options_given.push_back(opt->get_name());
    for (const CLI::Option* opt : sad_stages)
      if (opt->count() > 0) o.sad_stage_options_given.push_back(opt->get_name());
    o.census_window_given = sad_stages[1]->count() > 0;
    for (const CLI::Option* opt : sgm_options)
      if (opt->count() > 0) {
        o.sgm_options_given.push_back(opt->get_name());
        o.sad_stage_options_given.push_back(opt->get_name());
      }
    return run(o, command);
  });
}
