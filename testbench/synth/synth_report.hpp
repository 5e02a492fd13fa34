// synth.json and synth.md of stereo_synth: the netlist's counts per module and in total beside the SystemC
// model's estimate for the same blocks, the deepest paths with an Fmax estimate, and the device fit.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "cyclone2.hpp"
#include "netlist_stats.hpp"
#include "resources.hpp"
#include "stereo/config.hpp"

namespace synth {

struct ReportInput {
  stereo::PipelineConfig config;
  const rtl::Cyclone2Device* device = nullptr;
  const Netlist* netlist = nullptr;
  const rtl::ResourceEstimate* estimate = nullptr;
  std::string estimate_prefix;  // the estimated StereoTop's sc_object name (block names start with it + ".")
  DelayModel delays;
  std::string command;
  std::string yosys_version;
  double yosys_seconds = 0.0;
  std::string log_file, netlist_file, script_file;
};

// Which estimator blocks each HDL module stands for (the estimate of a module = the sum of those blocks).
const std::vector<std::pair<std::string, std::vector<std::string>>>& moduleBlocks();

nlohmann::json buildReport(const ReportInput& in);
std::string markdownReport(const nlohmann::json& report);

}  // namespace synth
