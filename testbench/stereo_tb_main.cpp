// stereo_tb: streams a stereo pair through the cycle-accurate SystemC model of the FPGA pipeline, proves the
// output equals the golden model at every pixel, scores it against ground truth and cv::StereoBM, and reports
// cycles, latency, frame rate at the FPGA clock and the memory the design occupies.
// Exit status: 0 ran and matched; 1 verification failed; 2 bad usage or input (one line on stderr).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <systemc>

#include "cyclone2.hpp"
#include "frame_scorer.hpp"
#include "golden/sgbm_options.hpp"
#include "report.hpp"
#include "report_html.hpp"
#include "run_inputs.hpp"
#include "sc_tool.hpp"
#include "stereo/cli.hpp"
#include "stereo/disparity_pictures.hpp"
#include "stereo/html_page.hpp"
#include "stereo/errors.hpp"
#include "stereo/ground_truth.hpp"
#include "stereo/image_io.hpp"
#include "stereo/matching_options.hpp"
#include "stereo/metrics.hpp"
#include "stereo/metrics_json.hpp"
#include "stereo/mode_options.hpp"
#include "stereo/output_paths.hpp"
#include "stereo/progress.hpp"
#include "stereo/sanity.hpp"
#include "stereo/scene_options.hpp"
#include "stereo/warnings.hpp"
#include "testbench.hpp"

namespace {

struct Options {
  std::string left, right, gt, out_dir, report;
  double gt_scale = 0.0;
  int window = 9;
  int disparities = 64;
  int parallel_units = 0;  // 0 = disparities (fully parallel)
  int max_width = 1024;
  double clock_mhz = 50.0;
  double target_fps = 50.0;
  int frames = 2;
  std::uint64_t seed = 1;
  double input_gap_prob = 0.0;
  double output_stall_prob = 0.0;
  long long reset_at_cycle = -1;
  bool quiet = false;
  std::string device = rtl::Cyclone2::kDefaultDevice;
  stereo::ModeOptions matching;
  bool window_given = false;
  bool frames_given = false;
  std::string model = "systemc";
  std::string synthesis;  // a stereo_synth synth.json of this configuration
  tb::VcdOptions vcd;     // --vcd, --vcd-start, --vcd-cycles, --vcd-signals (waveform.hpp)
  std::string export_vectors;  // --export-vectors DIR (vector_export.hpp)
  stereo::MatchingOptions stages;  // the matching stages: --cost, --census-window, --lr-check, --median
  golden::SgbmOptions sgbm;        // cv::StereoSGBM's --sgbm-* parameters (run with ground truth)
  // Pictures and report.html (docs/report.md): the command line the page shows.
  std::string command_line;
  std::string progress = "auto";  // --progress auto|always|never
  // --scene/--frame-id, --mask/--mask-kind, --require-target/--require-fit and what the sanity checks need (cli11)
  stereo::SceneOptions scene;
  std::string mask, mask_kind;
  bool require_target = false, require_fit = false;
  bool disparities_given = false, max_width_given = false;
  std::vector<std::string> waveform_options_given;  // --vcd-start/--vcd-cycles/--vcd-signals on the command line
};

// The evaluation mask: --mask (its kind from --mask-kind or the file's name), else the scene's published one.
std::optional<stereo::SceneMask> evaluationMask(const Options& o, const std::optional<stereo::Scene>& scene,
                                                bool has_truth, stereo::Warnings& warnings) {
  if (o.mask.empty()) {
    if (!o.mask_kind.empty()) warnings.add("no_effect", "--mask-kind has no effect without --mask");
    if (!scene || !has_truth || !o.gt.empty()) return std::nullopt;  // a --gt of one's own has no published mask
    return stereo::publishedMask(*scene);
  }
  if (!has_truth) throw stereo::InputError("--mask needs ground truth (--gt or a --scene that has it)");
  return stereo::SceneMask{o.mask, stereo::maskKindFor(o.mask, o.mask_kind)};
}

std::string defaultScene(const std::string& file) {
  return (std::filesystem::path(STEREO_DEFAULT_SCENE_DIR) / file).string();
}

double defaultGtScale(const std::string& gt, double given) {
  if (given > 0.0) return given;
  const std::string ext = std::filesystem::path(gt).extension().string();
  if (ext == ".pfm" || ext == ".PFM") return 1.0;
  throw stereo::InputError("--gt-scale is required for ground truth '" + gt + "' (only PFM defaults to 1)");
}

void printSummary(const Options& o, const tb::RunDescription& run, const tb::SimResult& sim,
                  const std::optional<tb::Accuracy>& acc, const nlohmann::json& report) {
  const auto& hw = report["hardware"];
  std::printf("stereo_tb: %s + %s, %dx%d, %s, %d frame(s)\n", run.left.c_str(), run.right.c_str(), run.width,
              run.height, report["config"]["canonical"].get<std::string>().c_str(), run.frames);
  std::printf("  verification : %s — %lld pixels compared with the golden model, %lld value and %lld validity "
              "mismatches, %lld missing, %zu protocol violations%s\n",
              sim.passed() ? "PASS" : "FAIL", sim.compared_pixels, sim.golden_mismatches, sim.validity_mismatches,
              sim.missing_pixels, sim.violations.size(), sim.watchdog_fired ? ", WATCHDOG" : "");
  if (sim.abandonedFrames() > 0)
    std::printf("                 reset at cycle %lld cut %d frame(s); the frames after it were checked in full\n",
                run.options.reset_at_cycle, sim.abandonedFrames());
  for (const tb::Mismatch& m : sim.first_mismatches)
    std::printf("    frame %d (%d, %d): expected %d, got %d (-1 = invalid)\n", m.frame, m.x, m.y, m.expected, m.got);
  for (const tb::Violation& v : sim.violations)
    std::printf("    cycle %lld %s: %s\n", v.cycle, v.interface_name.c_str(), v.rule.c_str());
  std::printf("  timing       : %lld cycles/frame (first input to last output), latency %lld cycles, "
              "steady state %lld cycles/frame\n",
              hw["cycles_per_frame"].get<long long>(), hw["latency_cycles"].get<long long>(),
              hw["steady_state_cycles_per_frame"].get<long long>());
  std::printf("  frame rate   : %.1f fps at %.1f MHz (target %.1f fps: %s)\n", hw["fps"].get<double>(), o.clock_mhz,
              o.target_fps, hw["meets_target"].get<bool>() ? "met" : "NOT met");
  std::printf("  memory       : %lld line-buffer bits in %d M4K blocks\n", hw["line_buffer_bits"].get<long long>(),
              hw["m4k_blocks"].get<int>());
  if (hw.contains("resources") && hw.contains("device")) {
    const auto& r = hw["resources"];
    const auto& d = hw["device"];
    std::printf("  resources    : %lld LEs, %lld registers, %d M4K blocks, %d multipliers (estimate): %.1f %% of the "
                "%s's LEs, %.1f %% of its M4K blocks — %s\n",
                r["logic_elements"].get<long long>(), r["registers"].get<long long>(), r["m4k_blocks"].get<int>(),
                r["multipliers"].get<int>(), 100.0 * d["le_utilisation"].get<double>(),
                d["name"].get<std::string>().c_str(), 100.0 * d["m4k_utilisation"].get<double>(),
                d["fits"].get<bool>() ? "fits" : "does NOT fit");
  }
  if (hw.contains("synthesis")) {
    const auto& s = hw["synthesis"];
    std::printf("  synthesis    : %lld .. %lld LEs, %lld registers, %lld M4K blocks, Fmax ~%.0f MHz (assumed delays; "
                "%s the %.1f MHz clock): %.1f %% of the %s's LEs — %s; %.3f x the estimate (%s)\n",
                s["logic_elements_packed"].get<long long>(), s["logic_elements"].get<long long>(),
                s["flip_flops"].get<long long>(), s["m4k_blocks"].get<long long>(), s["fmax_mhz"].get<double>(),
                s["fmax_mhz"].get<double>() >= o.clock_mhz ? "meets" : "BELOW", o.clock_mhz,
                100.0 * s["le_utilisation"].get<double>(), s["device"].get<std::string>().c_str(),
                s["fits"].get<bool>() ? "fits" : "does NOT fit", s["ratio_to_estimate"].get<double>(),
                s["file"].get<std::string>().c_str());
  }
  if (acc) {
    std::printf("  accuracy     : bad>1px %.2f %%, bad>2px %.2f %%, avg err %.2f px, coverage %.1f %% (model)\n",
                100 * acc->model.bad1, 100 * acc->model.bad2, acc->model.avg_err, 100 * acc->model.coverage);
    std::printf("                 bad>3px %.2f %%, D1 (KITTI) %.2f %% (model)\n", 100 * acc->model.bad3, 100 * acc->model.d1);
    if (report["accuracy"].contains("mask"))
      std::printf("                 bad>1px %.2f %%, D1 %.2f %% over the %s mask %s (model)\n",
                  100 * report["accuracy"]["mask"]["bad1"].get<double>(),
                  100 * report["accuracy"]["mask"]["d1"].get<double>(),
                  report["accuracy"]["mask"]["kind"].get<std::string>().c_str(),
                  report["accuracy"]["mask"]["file"].get<std::string>().c_str());
    if (acc->opencv_bm)
      std::printf("                 bad>1px %.2f %%, bad>2px %.2f %%, avg err %.2f px, coverage %.1f %% "
                  "(cv::StereoBM %s)\n",
                  100 * acc->opencv_bm->bad1, 100 * acc->opencv_bm->bad2, acc->opencv_bm->avg_err,
                  100 * acc->opencv_bm->coverage, acc->opencv_bm_params.c_str());
    if (acc->opencv_sgbm)
      std::printf("                 bad>1px %.2f %%, bad>2px %.2f %%, avg err %.2f px, coverage %.1f %% "
                  "(cv::StereoSGBM %s, %.4f s)\n",
                  100 * acc->opencv_sgbm->bad1, 100 * acc->opencv_sgbm->bad2, acc->opencv_sgbm->avg_err,
                  100 * acc->opencv_sgbm->coverage, acc->opencv_sgbm_params.c_str(), acc->opencv_sgbm_seconds);
  }
  if (sim.lockstep.enabled)
    std::printf("  lockstep     : %s — %lld cycles compared on every output port of the SystemC model and the "
                "Verilated HDL, %lld divergence(s)%s%s\n",
                sim.lockstep.first ? "FAIL" : "PASS", sim.lockstep.compared_cycles, sim.lockstep.divergences,
                sim.lockstep.first ? ", first at " : "",
                sim.lockstep.first ? sim.lockstep.first->describe().c_str() : "");
  else if (sim.model == tb::Model::kHdl)
    std::printf("  model        : the Verilated HDL (hdl/stereo_top.v)\n");
  std::printf("  simulation   : %lld cycles in %.2f s (%.0f cycles/s)\n", sim.simulated_cycles, sim.wall_seconds,
              report["simulation"]["cycles_per_second"].get<double>());
  if (!o.vcd.path.empty() && sim.vcd_first_cycle >= 0)
    std::printf("  waveform     : %s.vcd, cycles %lld .. %lld, %zu signals (%s); GTKWave: gtkwave %s\n",
                tb::vcdBase(o.vcd.path).c_str(), sim.vcd_first_cycle, sim.vcd_end_cycle - 1, sim.vcd_signals.size(),
                o.vcd.signals.c_str(), sim.gtkw_path.c_str());
}

// Where the run's files went, the summary's last line.
void printWritten(const std::vector<std::string>& files) {
  if (files.empty()) {
    std::printf("  files        : nothing written (--out-dir DIR writes report.html, report.json, the pictures and "
                "disparity.pfm)\n");
    return;
  }
  std::string list;
  for (const std::string& f : files) list += (list.empty() ? "" : ", ") + f;
  std::printf("  files        : %s\n", list.c_str());
}

// The pictures (disparity.png, gt.png, error.png, stereobm.png, stereosgbm.png) and report.html, staged in the output folder.
// Returns every file of the folder the run writes, report.json excepted, as paths.
std::vector<std::string> writePicturesAndPage(stereo::OutputStage& stage, const Options& o, const nlohmann::json& report,
                                              const rtl::Cyclone2Device& device, const stereo::DisparityMap& map,
                                              const cv::Mat1b& left, const stereo::DisparityMap* stereobm,
                                              const stereo::DisparityMap* stereosgbm, const stereo::GroundTruth* truth) {
  stereo::RunPictures p;
  p.left = &left;
  p.map = &map;
  p.map_title = "model (" + report["config"]["model"].get<std::string>() + ")";
  p.truth = truth;
  p.stereobm = stereobm;
  p.stereosgbm = stereosgbm;
  p.disparities = report["config"]["disparities"].get<int>();
  tb::HtmlInputs html;
  html.command_line = o.command_line;
  html.report = &report;
  html.device = &device;
  html.pictures = stereo::writeRunPictures(stage, p);
  html.files = {"report.html", "report.json", "disparity.pfm"};
  for (const stereo::PictureFile& f : html.pictures) html.files.push_back(f.file);
  const std::string page = stage.stage("report.html");
  std::ofstream out(page);
  out << tb::reportHtml(html);
  out.close();
  if (!out) throw stereo::InputError("cannot write '" + page + "'");
  std::vector<std::string> written;
  for (const std::string& f : html.files)
    if (f != "report.json") written.push_back((std::filesystem::path(stage.dir()) / f).string());
  return written;
}

// The run's inputs, checked: the scene (--scene) or the pair's files (--left/--right, else the embedded scene), the
// ground truth's file, and the numeric options that say how the run streams.
struct RunInputs {
  std::optional<double> given_scale;  // --gt-scale when given
  std::optional<stereo::Scene> scene;
  tb::RunDescription run;  // left, right, gt, frames, target_fps
};

RunInputs resolveInputs(const Options& o, stereo::Warnings& warnings) {
  RunInputs in;
  in.given_scale = o.gt_scale > 0.0 ? std::optional<double>(o.gt_scale) : std::nullopt;
  in.scene = stereo::openGivenScene(o.scene, in.given_scale, warnings);
  const std::optional<stereo::Scene>& scene = in.scene;
  if (scene && (!o.left.empty() || !o.right.empty()))
    throw stereo::InputError("--scene names the images: give --scene or --left/--right, not both");
  const bool default_scene = !scene && o.left.empty() && o.right.empty();
  if (!scene && !default_scene && (o.left.empty() || o.right.empty()))
    throw stereo::InputError(o.left.empty() ? "--left is missing (give both --left and --right, or neither)"
                                            : "--right is missing (give both --left and --right, or neither)");
  tb::RunDescription& run = in.run;
  run.left = scene ? scene->left : default_scene ? defaultScene("im0.png") : o.left;
  run.right = scene ? scene->right : default_scene ? defaultScene("im1.png") : o.right;
  run.gt = !o.gt.empty() ? o.gt : scene ? scene->gt : default_scene ? defaultScene("disp0GT.pfm") : "";
  if (o.gt_scale > 0.0 && o.gt.empty() && !scene)
    throw stereo::InputError("--gt-scale needs --gt (the embedded scene's ground truth is a PFM, in pixels)");
  run.target_fps = o.target_fps;
  run.frames = o.frames;
  if (o.frames < 1) throw stereo::ConfigError("--frames must be at least 1");
  if (!(o.clock_mhz > 0.0)) throw stereo::ConfigError("--clock-mhz must be positive");
  if (!(o.target_fps > 0.0)) throw stereo::ConfigError("--target-fps must be positive");
  if (!(o.input_gap_prob >= 0.0 && o.input_gap_prob < 1.0) || !(o.output_stall_prob >= 0.0 && o.output_stall_prob < 1.0))
    throw stereo::ConfigError("--input-gap-prob and --output-stall-prob must be in [0, 1)");
  if (o.reset_at_cycle < -1) throw stereo::ConfigError("--reset-at-cycle must be a cycle number (>= 0)");
  // A bare --report name lands in --out-dir (checked as the folder it creates).
  const bool report_as_given = std::filesystem::path(o.report).has_parent_path() || o.out_dir.empty();
  stereo::checkOutputPaths({{"--out-dir", o.out_dir, stereo::OutputPath::Kind::kFolder},
                            {"--report", report_as_given ? o.report : "", stereo::OutputPath::Kind::kFile},
                            {"--vcd", o.vcd.path.empty() ? "" : tb::vcdBase(o.vcd.path) + ".vcd",
                             stereo::OutputPath::Kind::kFile}});
  if (tb::parseModel(o.model) == tb::Model::kHdl && !o.vcd.path.empty() && o.vcd.signals != "ports")
    warnings.add("hdl_ports_only", tb::kHdlTraceNote);
  return in;
}

// The hardware's configuration from the matching and hardware options (and the scene's disparity range and width
// where those options are not given), validated.
stereo::PipelineConfig pipelineConfig(const Options& o, const std::optional<stereo::Scene>& scene) {
  o.matching.checkGiven();
  stereo::PipelineConfig config;
  config.sad.window = o.matching.openCv() && !o.window_given ? stereo::kOpenCvDefaultWindow : o.window;
  // A scene's disparity range, rounded up to what the mode (multiples of 16) and given SAD units allow; flags win.
  const int disparity_step = o.matching.openCv() ? (o.parallel_units > 16 ? o.parallel_units : 16)
                                                 : std::max(1, o.parallel_units);
  config.sad.disparities = scene && !o.disparities_given
                               ? stereo::sceneDisparities(*scene, disparity_step, o.disparities, 256)
                               : o.disparities;
  config.parallel_units = o.parallel_units == 0 ? config.sad.disparities : o.parallel_units;
  config.max_width = o.max_width;
  if (scene && !o.max_width_given) config.max_width = std::max(o.max_width, stereo::loadGray(scene->left).cols);
  if (o.matching.openCv()) {
    config.mode = stereo::Mode::kOpenCvBm;
    config.bm = o.matching.resolve(config.sad);
  }
  o.stages.checkGiven(o.matching.openCv());
  o.stages.applyTo(config.sad);
  config.validate();
  return config;
}

// The ground truth's scale: the scene's, --gt-scale, or 1 for a PFM.
double groundTruthScale(const Options& o, const RunInputs& in, const tb::RunFrames& frames) {
  if (frames.gt.empty()) return 0.0;
  if (in.scene && o.gt.empty()) return in.scene->gt_scale;
  return defaultGtScale(frames.gt.front(), o.gt_scale);
}

// The sanity checks before the run: the ground truth's range and scale, the pair's order. Returns the evaluation
// mask's pixels (empty without one).
cv::Mat1b checkBeforeRun(const RunInputs& in, const stereo::PipelineConfig& config, tb::PairSequence& pairs,
                         tb::GroundTruthFrames& truth, const std::optional<stereo::SceneMask>& mask_file,
                         stereo::Warnings& warnings) {
  cv::Mat1b mask;
  if (!truth.empty()) {
    const stereo::GroundTruth& first = truth.at(0);
    stereo::checkScaleForPfm(truth.files().front(), in.given_scale, warnings);
    stereo::checkGroundTruthRange(first, config.sad.disparities, in.run.width, warnings);
    if (mask_file) {
      mask = stereo::loadMask(mask_file->path, mask_file->kind);
      if (mask.size() != first.disparity.size())
        throw stereo::InputError("mask " + mask_file->path + " is not the size of the images");
    }
  }
  const tb::Frame first = pairs.load(0);
  stereo::checkPairOrder(first.left, first.right, config.sad.disparities, warnings);
  return mask;
}

// The output places, checked before the run, so a bad folder costs nothing and leaves nothing.
struct OutputPlaces {
  explicit OutputPlaces(const Options& o) {
    if (!o.out_dir.empty() || !o.report.empty()) stage.emplace(o.out_dir.empty() ? "." : o.out_dir);
    if (stage) {
      if (!o.out_dir.empty()) pfm_tmp = stage->stage("disparity.pfm");
      json_tmp = stage->stage(o.report.empty() ? "report.json" : o.report);
    }
  }
  std::optional<stereo::OutputStage> stage;
  std::string pfm_tmp, json_tmp;
};

tb::SimOptions simOptions(const Options& o, const stereo::PipelineConfig& config, tb::Model model,
                          stereo::Progress* progress) {
  tb::SimOptions s;
  s.config = config;
  s.clock_mhz = o.clock_mhz;
  s.seed = o.seed;
  s.vcd_path = o.vcd.path;
  s.vcd_start = o.vcd.start;
  s.vcd_cycles = o.vcd.cycles;
  s.vcd_signals = tb::TraceSelection::parse(o.vcd.signals);
  s.input_gap_probability = o.input_gap_prob;
  s.output_stall_probability = o.output_stall_prob;
  s.reset_at_cycle = o.reset_at_cycle;
  s.model = model;
  s.progress = progress;
  return s;
}

// report.json's sections beyond buildReport's (docs/report.md): the OpenCV mode's verdict, the sequence and the
// scene, the per-frame table, the device fit and the synthesis figures, the golden map's and the mask's scores, and
// the sanity warnings.
void addOpenCvVerdict(nlohmann::json& report, const tb::SimResult& sim, const tb::FrameScorer& scorer) {
  report["verification"]["opencv_compared_pixels"] = scorer.opencvCompared();
  report["verification"]["opencv_mismatches"] = scorer.opencvMismatches();
  if (scorer.config().bmLeftRightCheck()) {
    report["verification"]["opencv_border_vote_pixels"] = scorer.opencvBorderVotePixels();
    report["verification"]["opencv_unexplained"] = scorer.opencvUnexplained();
  }
  report["verification"]["passed"] = sim.passed() && scorer.opencvUnexplained() == 0;
}

void addInputSection(nlohmann::json& report, const Options& o, const RunInputs& in, const tb::RunFrames& frames) {
  if (frames.sequence) report["input"]["sequence"] = {{"left", frames.left.front()}, {"right", frames.right.front()}};
  if (in.scene)
    report["input"]["scene"] = {{"folder", o.scene.dir}, {"set", in.scene->set}, {"name", in.scene->name},
                                {"gt_scale", in.scene->gt_scale}, {"frame_id", in.scene->frame_id}};
}

void addHardwareSection(nlohmann::json& report, const tb::SimResult& sim, const rtl::Cyclone2Device& device,
                        const nlohmann::json& synthesis) {
  const rtl::DeviceFit fit = rtl::Cyclone2::fit(sim.footprint.resources.total, device);
  report["hardware"]["device"] = {{"name", device.name},
                                  {"le_utilisation", fit.le_utilisation},
                                  {"m4k_utilisation", fit.m4k_utilisation},
                                  {"fits", fit.fits}};
  if (!synthesis.is_null()) report["hardware"]["synthesis"] = synthesis;
}

void addAccuracySection(nlohmann::json& report, const tb::FrameScorer& scorer,
                        const std::optional<stereo::SceneMask>& mask_file) {
  if (scorer.goldenAccuracy()) report["accuracy"]["golden"] = stereo::toJson(*scorer.goldenAccuracy());
  if (scorer.accuracy() && scorer.maskedModel()) {
    report["accuracy"]["mask"] = stereo::toJson(*scorer.maskedModel());
    report["accuracy"]["mask"]["file"] = mask_file->path;
    report["accuracy"]["mask"]["kind"] = stereo::maskKindName(mask_file->kind);
    if (scorer.maskedStereoBm() && report["accuracy"].contains("opencv_bm"))
      report["accuracy"]["opencv_bm"]["mask"] = stereo::toJson(*scorer.maskedStereoBm());
    if (scorer.maskedStereoSgbm() && report["accuracy"].contains("opencv_sgbm"))
      report["accuracy"]["opencv_sgbm"]["mask"] = stereo::toJson(*scorer.maskedStereoSgbm());
  }
}

nlohmann::json assembleReport(const Options& o, const RunInputs& in, const tb::RunDescription& run,
                              const tb::SimResult& sim, const tb::RunFrames& frames, const tb::PairSequence& pairs,
                              const tb::FrameScorer& scorer, const rtl::Cyclone2Device& device,
                              const nlohmann::json& synthesis, const std::optional<stereo::SceneMask>& mask_file,
                              stereo::Warnings& warnings) {
  nlohmann::json report = tb::buildReport(run, sim, scorer.accuracy());
  if (run.options.config.openCvMode()) addOpenCvVerdict(report, sim, scorer);
  addInputSection(report, o, in, frames);
  report["frames"] = scorer.frameTable(pairs);
  report["simulation"]["peak_frames_held"] = sim.peak_frames_held;
  report["simulation"]["golden_seconds"] = scorer.goldenSeconds();
  addHardwareSection(report, sim, device, synthesis);
  if (scorer.accuracy()) report["simulation"]["opencv_bm_seconds"] = scorer.opencvBmSeconds();
  addAccuracySection(report, scorer, mask_file);
  if (scorer.accuracy()) stereo::checkAccuracy(scorer.accuracy()->model, "the model", warnings);
  report["warnings"] = warnings.toJson();
  return report;
}

// The files of the output folder (--out-dir, --report), committed together; returns their paths.
std::vector<std::string> writeOutputs(OutputPlaces& places, const Options& o, const nlohmann::json& report,
                                      const rtl::Cyclone2Device& device, const tb::FrameScorer& scorer,
                                      tb::GroundTruthFrames& truth) {
  std::vector<std::string> written;
  if (!places.stage) return written;
  stereo::OutputStage& stage = *places.stage;
  if (!places.pfm_tmp.empty()) {
    stereo::writeDisparityPfm(places.pfm_tmp, *scorer.delivered());
    written = writePicturesAndPage(stage, o, report, device, *scorer.delivered(), scorer.deliveredLeft(),
                                   scorer.deliveredStereoBm(), scorer.deliveredStereoSgbm(),
                                   truth.empty() ? nullptr : &truth.at(scorer.deliveredIndex()));
  }
  std::ofstream(places.json_tmp) << report.dump(2) << '\n';
  stage.commit();
  written.push_back(o.report.empty() ? (std::filesystem::path(stage.dir()) / "report.json").string()
                                     : std::filesystem::path(o.report).has_parent_path()
                                           ? o.report
                                           : (std::filesystem::path(stage.dir()) / o.report).string());
  return written;
}

// Why the run failed ("" = passed): the testbench's verdict, then --require-target, --require-fit and the OpenCV
// mode's comparison with cv::StereoBM.
std::string failureReason(const Options& o, const tb::SimResult& sim, const nlohmann::json& report,
                          const rtl::Cyclone2Device& device, long long opencv_unexplained) {
  std::string reason = sim.failureReason();
  if (o.require_target && !report["hardware"]["meets_target"].get<bool>())
    reason += std::string(reason.empty() ? "" : "; ") + "the frame rate " +
              std::to_string(static_cast<long long>(report["hardware"]["fps"].get<double>())) + " fps misses " +
              "--target-fps " + std::to_string(static_cast<long long>(o.target_fps)) + " (--require-target)";
  if (o.require_fit && !report["hardware"]["device"]["fits"].get<bool>())
    reason += std::string(reason.empty() ? "" : "; ") + "the design does not fit the " + device.name + " (--require-fit)";
  if (opencv_unexplained > 0)
    reason += (reason.empty() ? "" : "; ") + std::to_string(opencv_unexplained) + " pixel(s) differ from cv::StereoBM";
  return reason;
}

int run(const Options& o) {
  stereo::Warnings warnings("stereo_tb");
  if (o.vcd.path.empty())
    for (const std::string& name : o.waveform_options_given)
      warnings.add("no_effect", name + " has no effect without --vcd");
  RunInputs in = resolveInputs(o, warnings);
  tb::RunDescription& run = in.run;
  const tb::Model model = tb::parseModel(o.model);
  const stereo::PipelineConfig config = pipelineConfig(o, in.scene);
  if (model != tb::Model::kSystemC) tb::hdl::checkSupported(config, tb::hdl::defaultToolchain());
  if (config.bmLeftRightCheck() && !config.bmConfig().openCvShortPath())
    warnings.add("opencv_bug", "cv::StereoBM's 32-bit path (prefilter cap > 31 or window > 21) corrupts its left-right "
                               "check (an OpenCV 4.6 bug): the differences from it are reported, not a verdict");
  const rtl::Cyclone2Device& device = rtl::Cyclone2::find(o.device);
  const nlohmann::json synthesis =
      o.synthesis.empty() ? nlohmann::json() : tb::synthesisSummary(o.synthesis, config, device.name);

  // The frames: --frames copies of one pair, or the frames of two sequences (pattern or folder; --frames limits).
  const tb::RunFrames frames =
      tb::listRunFrames(run.left, run.right, run.gt, o.frames, o.frames_given ? static_cast<std::size_t>(o.frames) : 0);
  run.frames = static_cast<int>(frames.left.size());
  // --quiet silences the automatic progress line too; --progress always still shows it.
  stereo::Progress progress("stereo_tb", o.quiet && o.progress == "auto" ? stereo::ProgressMode::kNever
                                                                          : stereo::parseProgressMode(o.progress));
  tb::PairSequence pairs(frames.left, frames.right, config, progress.enabled() ? &progress : nullptr);
  run.width = pairs.frameSize(0).width;
  run.height = pairs.frameSize(0).height;

  // Ground truth: checked before the run (the first frame's; a sequence's others as their frames finish).
  tb::GroundTruthFrames truth(frames.gt, groundTruthScale(o, in, frames), pairs);
  const std::optional<stereo::SceneMask> mask_file = evaluationMask(o, in.scene, !truth.empty(), warnings);
  const cv::Mat1b mask = checkBeforeRun(in, config, pairs, truth, mask_file, warnings);
  // cv::StereoSGBM beside cv::StereoBM: scored on every frame with ground truth, so it needs some.
  o.sgbm.checkGiven(!truth.empty(), "ground truth (--gt, or a --scene that has it)");
  std::optional<golden::SgbmParams> sgbm_params;
  if (!truth.empty()) {
    sgbm_params = o.sgbm.resolve(config.sad);
    golden::checkSgbmParams(*sgbm_params, pairs.frameSize(0));
  }
  if (!o.export_vectors.empty()) tb::checkExportDir(o.export_vectors, config);
  OutputPlaces places(o);
  tb::VectorRecorder vectors;

  run.options = simOptions(o, config, model, progress.enabled() ? &progress : nullptr);
  run.options.vectors = o.export_vectors.empty() ? nullptr : &vectors;
  // The seed matters only when the testbench makes random choices (input gaps, output stalls); report.json's
  // config.seed keeps it in any case.
  const bool random_choices = o.input_gap_prob > 0.0 || o.output_stall_prob > 0.0;
  if (!o.quiet && random_choices)
    std::fprintf(stderr, "stereo_tb: seed %llu\n", static_cast<unsigned long long>(o.seed));

  tb::FrameScorer scorer(config, truth, mask, !o.out_dir.empty(), sgbm_params);
  const tb::SimResult sim = tb::runSimulation(run.options, pairs, [&](const tb::FrameOutcome& f) { scorer(f); });
  scorer.finish(pairs.goldenSeconds());
  if (!scorer.delivered())
    throw stereo::ConfigError("--reset-at-cycle " + std::to_string(o.reset_at_cycle) +
                              " cut every frame: stream more --frames or reset later");

  const nlohmann::json report =
      assembleReport(o, in, run, sim, frames, pairs, scorer, device, synthesis, mask_file, warnings);
  std::vector<std::string> written = writeOutputs(places, o, report, device, scorer, truth);
  if (!o.export_vectors.empty())
    for (const std::string& path : tb::writeVectors(o.export_vectors, vectors,
                                                    {config, o.clock_mhz, sim.dut_error, sim.dut_error_code}))
      written.push_back(path);
  if (!o.quiet) {
    printSummary(o, run, sim, scorer.accuracy(), report);
    if (config.openCvMode())
      std::printf("  opencv       : %lld of %lld pixels differ from cv::StereoBM (%s)\n", scorer.opencvMismatches(),
                  scorer.opencvCompared(), config.bmConfig().describe().c_str());
    if (config.bmLeftRightCheck())
      std::printf("                 %lld of them where the border columns' votes decide the left-right check (the "
                  "hardware computes no clamped window), %lld otherwise\n",
                  scorer.opencvBorderVotePixels(), scorer.opencvUnexplained());
    printWritten(written);
  }
  if (!o.vcd.path.empty() && sim.vcd_first_cycle < 0)
    std::fprintf(stderr, "stereo_tb: warning: the run ended at cycle %lld, before --vcd-start %lld: no waveform written\n",
                 sim.simulated_cycles, o.vcd.start);
  return tb::verdict("stereo_tb", failureReason(o, sim, report, device, scorer.opencvUnexplained()));
}

}  // namespace

int sc_main(int argc, char* argv[]) {
  // SystemC's informational messages (e.g. the trace time unit) are not the tool's output.
  sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  Options o;
  CLI::App app{"Cycle-accurate SystemC model of an FPGA SAD stereo pipeline: run, verify, report.", "stereo_tb"};
  stereo::setUpTool(app, "stereo_tb", tb::toolLibraries());
  namespace group = stereo::cli;
  app.add_option("--left", o.left,
                 "left image, or a sequence: a printf pattern (left_%04d.png) or a folder (default: the embedded scene)")
      ->group(group::kInput);
  app.add_option("--right", o.right, "right image, or a sequence like --left's")->group(group::kInput);
  app.add_option("--gt", o.gt,
                 "left ground truth (PFM, or 8/16-bit PNG/PGM with --gt-scale); a pattern or folder for a sequence")
      ->group(group::kInput);
  app.add_option("--gt-scale", o.gt_scale, "ground-truth value / scale = disparity (PFM: 1)")
      ->check(stereo::positiveNumber())
      ->group(group::kInput);
  CLI::Option* window = app.add_option("--window", o.window,
                                       "matching window, odd, 3..31 (1..31 with --aggregation sgm; opencv-bm: 5..31, "
                                       "default 21)")
                            ->capture_default_str()
                            ->group(group::kMatching);
  app.add_option("--disparities", o.disparities, "disparity levels, 1..256")->capture_default_str()->group(group::kMatching);
  app.add_option("--parallel-units", o.parallel_units, "SAD units P, divides disparities (default: disparities)")
      ->group(group::kHardware);
  app.add_option("--max-width", o.max_width, "widest line the line buffers hold")->capture_default_str()
      ->group(group::kHardware);
  app.add_option("--clock-mhz", o.clock_mhz, "FPGA clock")->capture_default_str()->group(group::kHardware);
  app.add_option("--target-fps", o.target_fps, "frame-rate target")->capture_default_str()->group(group::kHardware);
  CLI::Option* frames =
      app.add_option("--frames", o.frames, "frames streamed back to back: copies of one pair, or at most N of a sequence")
          ->capture_default_str()
          ->group(group::kInput);
  app.add_option("--out-dir", o.out_dir,
                 "writes report.html, report.json, disparity.pfm and the pictures (disparity.png, gt.png, error.png, "
                 "stereobm.png, stereosgbm.png)")
      ->group(group::kOutput);
  app.add_option("--report", o.report, "report.json path (default: <out-dir>/report.json)")->group(group::kOutput);
  tb::addVcdOptions(app, o.vcd, group::kOutput);
  app.add_option("--export-vectors", o.export_vectors,
                 "write the run's stimulus, expected beats and a self-checking Verilog bench of hdl/stereo_top.v "
                 "(with run_icarus.sh) into this folder")
      ->group(group::kOutput);
  app.add_option("--seed", o.seed, "seed of the testbench's random choices")->capture_default_str()
      ->group(group::kFaults);
  app.add_option("--input-gap-prob", o.input_gap_prob, "sources idle between beats with this probability")
      ->capture_default_str()
      ->group(group::kFaults);
  app.add_option("--output-stall-prob", o.output_stall_prob, "the sink drops ready with this probability")
      ->capture_default_str()
      ->group(group::kFaults);
  app.add_option("--reset-at-cycle", o.reset_at_cycle, "assert reset at this cycle (frames it cuts are dropped)")
      ->group(group::kFaults);
  app.add_flag("--quiet", o.quiet, "no summary on stdout")->group(group::kOutput);
  app.add_option("--model", o.model,
                 "systemc (the SystemC model), hdl (the Verilated Verilog of hdl/, built on first use) or lockstep "
                 "(both, every output port compared in every cycle)")
      ->check(CLI::IsMember({"systemc", "hdl", "lockstep"}))
      ->capture_default_str()
      ->group(group::kHardware);
  app.add_option("--device", o.device, "Cyclone II part the resource estimate is checked against")
      ->capture_default_str()
      ->group(group::kHardware);
  app.add_option("--synthesis", o.synthesis,
                 "synth.json of stereo_synth for this configuration: its netlist figures join the report")
      ->group(group::kHardware);
  stereo::addModeOptions(app, o.matching);
  stereo::addMatchingOptions(app, o.stages);
  golden::addSgbmOptions(app, o.sgbm);
  stereo::addProgressOption(app, o.progress);
  o.command_line = stereo::commandLine(argc, argv);
  // --scene, --mask, --require-target/--require-fit (cli11)
  stereo::addSceneOptions(app, o.scene);
  app.add_option("--mask", o.mask,
                 "evaluation mask (metrics also over it; kind from the name: nonocc, all, disc, mask0nocc, a KITTI "
                 "disp_noc file; default: the scene's published mask)")
      ->group(group::kInput);
  app.add_option("--mask-kind", o.mask_kind, "how to read --mask when its name does not tell")
      ->check(CLI::IsMember({"nonocc", "all", "disc", "mask0nocc", "known"}))
      ->group(group::kInput);
  app.add_flag("--require-target", o.require_target, "exit 1 when the frame rate misses --target-fps (for CI)")
      ->group(group::kHardware);
  app.add_flag("--require-fit", o.require_fit, "exit 1 when the design does not fit --device (for CI)")
      ->group(group::kHardware);
  return stereo::runTool("stereo_tb", app, argc, argv, [&] {
    o.disparities_given = app.count("--disparities") > 0;
    o.max_width_given = app.count("--max-width") > 0;
    for (const char* name : {"--vcd-start", "--vcd-cycles", "--vcd-signals"})
      if (app.count(name) > 0) o.waveform_options_given.push_back(name);
    o.window_given = window->count() > 0;
    o.frames_given = frames->count() > 0;
    return run(o);
  });
}
