// report.json: every figure of a stereo_tb run, measured, with the model's own formulas beside the measurements.
// Keys are defined in docs/report.md.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "stereo/metrics.hpp"
#include "testbench.hpp"

namespace tb {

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
  double golden_seconds = 0.0;
  double lr_rejected = 0.0;  // issue 10: tb::lrRejectedFraction of the same frame
};

nlohmann::json buildReport(const RunDescription& run, const SimResult& sim, const std::optional<Accuracy>& accuracy);

// report.json's hardware.synthesis: the netlist figures of a stereo_synth synth.json, which must be of `config`
// (SAD mode; window, disparities, parallel units and line width equal). Throws stereo::InputError when the file
// is not a readable synth.json, stereo::ConfigError when it is of another configuration.
nlohmann::json synthesisSummary(const std::string& synth_json, const stereo::PipelineConfig& config);

// A tool's exit status from the run's failure reason (SimResult::failureReason(), "" = passed): 0, or 1 with
// "<tool>: verification FAILED: <reason>" on stderr.
int verdict(const std::string& tool, const std::string& failure_reason);

// fps = clock / steady-state cycles per frame.
double framesPerSecond(double clock_mhz, long long cycles_per_frame);

}  // namespace tb
