// report.json: every figure of a stereo_tb run, measured, with the model's own formulas beside the measurements.
// Keys are defined in docs/report.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "stereo/metrics.hpp"
#include "testbench.hpp"

namespace tb {

// --model's names, as report.json's config.model has them: "systemc", "hdl" or "lockstep". parseModel throws
// stereo::ConfigError for any other name.
const char* modelName(Model m);
Model parseModel(const std::string& name);

struct RunDescription {
  std::string left, right, gt;
  int width = 0, height = 0;
  SimOptions options;
  double target_fps = 50.0;
  int frames = 1;
};

struct Accuracy {
  stereo::Metrics model;                    // the SystemC model's output (frame 0) against ground truth
  std::optional<stereo::Metrics> opencv_bm; // cv::StereoBM on the same pair, scored the same way
  std::string opencv_bm_params;
  double opencv_bm_seconds = 0.0;
  std::optional<stereo::Metrics> opencv_sgbm; // cv::StereoSGBM on the same pair (run with ground truth only)
  std::string opencv_sgbm_params;
  double opencv_sgbm_seconds = 0.0;
  double golden_seconds = 0.0;
  double lr_rejected = 0.0;  // the left-right check's share: tb::lrRejectedFraction of the same frame
};

nlohmann::json buildReport(const RunDescription& run, const SimResult& sim, const std::optional<Accuracy>& accuracy);

// report.json's hardware.synthesis: the netlist figures of a stereo_synth synth.json, which must be of `config` on
// `device` (every field that changes the hardware equal: synthesisMismatches). Throws stereo::InputError when the
// file is not a readable synth.json, stereo::ConfigError naming each differing field when it is of another design.
nlohmann::json synthesisSummary(const std::string& synth_json, const stereo::PipelineConfig& config,
                                const std::string& device);
// The fields in which a synth.json (parsed) differs from `config` on `device`, each as "<field> <synth.json's value>
// (this run: <value>)": mode, cost, census window (when both use census), lr-check, median, window, disparities,
// parallel units, max width, device. Empty when it is of this design.
std::vector<std::string> synthesisMismatches(const nlohmann::json& synth, const stereo::PipelineConfig& config,
                                             const std::string& device);

// A tool's exit status from the run's failure reason (SimResult::failureReason(), "" = passed): 0, or 1 with
// "<tool>: verification FAILED: <reason>" on stderr.
int verdict(const std::string& tool, const std::string& failure_reason);

// fps = clock / steady-state cycles per frame.
double framesPerSecond(double clock_mhz, long long cycles_per_frame);

}  // namespace tb
