#include "report.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "matching_report.hpp"
#include "stereo/cli.hpp"
#include "stereo/metrics_json.hpp"

#include "stereo/errors.hpp"
#include "timing.hpp"

namespace tb {

namespace {

// The Cyclone II estimate (rtl_model/resources.hpp): the totals, then the per-block lines.
nlohmann::json resourcesJson(const rtl::ResourceEstimate& e) {
  const auto figures = [](const rtl::Resources& r) {
    return nlohmann::json{{"logic_elements", r.logic_elements}, {"luts", r.luts},
                          {"registers", r.registers},           {"m4k_blocks", r.m4k_blocks},
                          {"memory_bits", r.memory_bits},       {"multipliers", r.multipliers}};
  };
  nlohmann::json j = figures(e.total);
  j["logic_elements_packed_min"] = e.total.packedLowerBound();
  j["blocks"] = nlohmann::json::array();
  for (const rtl::BlockResources& b : e.blocks) {
    nlohmann::json line = figures(b.resources);
    line["block"] = b.block;
    line["instances"] = b.instances;
    line["detail"] = b.detail;
    j["blocks"].push_back(line);
  }
  j["not_estimated"] = e.not_estimated;
  return j;
}

}  // namespace

const char* modelName(Model m) {
  switch (m) {
    case Model::kSystemC: return "systemc";
    case Model::kHdl: return "hdl";
    case Model::kLockstep: return "lockstep";
  }
  return "?";
}

Model parseModel(const std::string& name) {
  if (name == "systemc") return Model::kSystemC;
  if (name == "hdl") return Model::kHdl;
  if (name == "lockstep") return Model::kLockstep;
  throw stereo::ConfigError("--model must be systemc, hdl or lockstep, got '" + name + "'");
}

int verdict(const std::string& tool, const std::string& failure_reason) {
  if (failure_reason.empty()) return stereo::kExitOk;
  std::fprintf(stderr, "%s: verification FAILED: %s\n", tool.c_str(), failure_reason.c_str());
  return stereo::kExitVerificationFailed;
}

double framesPerSecond(double clock_mhz, long long cycles_per_frame) {
  return cycles_per_frame > 0 ? clock_mhz * 1e6 / static_cast<double>(cycles_per_frame) : 0.0;
}

nlohmann::json buildReport(const RunDescription& run, const SimResult& sim, const std::optional<Accuracy>& accuracy) {
  const stereo::PipelineConfig& c = run.options.config;
  nlohmann::json j;
  j["input"] = {{"left", run.left}, {"right", run.right}, {"width", run.width}, {"height", run.height}};
  if (!run.gt.empty()) j["input"]["gt"] = run.gt;
  j["config"] = {{"canonical", c.describe()},
                 {"mode", c.openCvMode() ? "opencv-bm" : "sad"},
                 {"window", c.sad.window},
                 {"disparities", c.sad.disparities},
                 {"parallel_units", c.parallel_units},
                 {"max_width", c.max_width},
                 {"clock_mhz", run.options.clock_mhz},
                 {"target_fps", run.target_fps},
                 {"frames", run.frames},
                 {"seed", run.options.seed},
                 {"input_gap_prob", run.options.input_gap_probability},
                 {"output_stall_prob", run.options.output_stall_probability},
                 {"reset_at_cycle", run.options.reset_at_cycle}};
  if (c.openCvMode()) j["config"]["opencv_bm"] = c.bmConfig().describe();
  j["config"]["model"] = modelName(run.options.model);

  const long long steady = sim.steadyStateCyclesPerFrame();
  const double fps = framesPerSecond(run.options.clock_mhz, steady);
  const FrameTiming& t0 = sim.timing.at(std::min(sim.firstCompleteFrame(), sim.timing.size() - 1));
  j["hardware"] = {
      {"cycles_per_frame", sim.cyclesPerFrame()},
      {"cycles_per_frame_formula", rtl::Timing::cyclesPerFrame(c, run.width, run.height)},
      {"latency_cycles", t0.latency_max},
      {"latency_cycles_min", t0.latency_min},
      {"latency_formula", rtl::Timing::latencyCycles(c)},
      {"steady_state_cycles_per_frame", steady},
      {"steady_state_formula", rtl::Timing::steadyStateCyclesPerFrame(c, run.width, run.height)},
      {"steady_state_method", sim.steadyStateMeasuredBackToBack() ? "back_to_back" : "single_frame"},
      {"fps", fps},
      {"meets_target", fps >= run.target_fps},
      {"line_buffer_bits", sim.footprint.line_buffers.bits},
      {"m4k_blocks", sim.footprint.line_buffers.m4k_blocks},
      {"sad_units", sim.footprint.sad_units},
      {"wta_comparators", sim.footprint.comparator_nodes}};
  j["hardware"]["resources"] = resourcesJson(sim.footprint.resources);

  nlohmann::json violations = nlohmann::json::array();
  for (const Violation& v : sim.violations)
    violations.push_back({{"cycle", v.cycle}, {"interface", v.interface_name}, {"rule", v.rule}});
  nlohmann::json mismatches = nlohmann::json::array();
  for (const Mismatch& m : sim.first_mismatches)
    mismatches.push_back({{"frame", m.frame}, {"x", m.x}, {"y", m.y}, {"expected", m.expected}, {"got", m.got}, {"cycle", m.cycle}});
  j["verification"] = {{"passed", sim.passed()},
                       {"compared_pixels", sim.compared_pixels},
                       {"golden_mismatches", sim.golden_mismatches},
                       {"validity_mismatches", sim.validity_mismatches},
                       {"dirty_invalid_beats", sim.dirty_invalid_beats},
                       {"missing_pixels", sim.missing_pixels},
                       {"abandoned_frames", sim.abandonedFrames()},
                       {"protocol_violations", violations},
                       {"first_mismatches", mismatches},
                       {"dut_status_error", sim.dut_error},
                       {"dut_status_code", sim.dut_error_code},
                       {"watchdog_fired", sim.watchdog_fired}};
  if (sim.lockstep.enabled) {
    nlohmann::json first = nullptr;
    if (sim.lockstep.first)
      first = {{"cycle", sim.lockstep.first->cycle},
               {"port", sim.lockstep.first->port},
               {"systemc", sim.lockstep.first->systemc},
               {"hdl", sim.lockstep.first->hdl}};
    j["verification"]["lockstep"] = {{"compared_cycles", sim.lockstep.compared_cycles},
                                     {"divergences", sim.lockstep.divergences},
                                     {"first_divergence", first}};
  }
  if (accuracy) {
    j["accuracy"] = stereo::toJson(accuracy->model);
    if (accuracy->opencv_bm) {
      j["accuracy"]["opencv_bm"] = stereo::toJson(*accuracy->opencv_bm);
      j["accuracy"]["opencv_bm"]["params"] = accuracy->opencv_bm_params;
    }
    if (accuracy->opencv_sgbm) {
      j["accuracy"]["opencv_sgbm"] = stereo::toJson(*accuracy->opencv_sgbm);
      j["accuracy"]["opencv_sgbm"]["params"] = accuracy->opencv_sgbm_params;
      j["accuracy"]["opencv_sgbm"]["seconds"] = accuracy->opencv_sgbm_seconds;
    }
  }
  addMatchingReport(j, c, accuracy);  // the matching stages' config and accuracy keys
  j["simulation"] = {{"simulated_cycles", sim.simulated_cycles},
                     {"wall_seconds", sim.wall_seconds},
                     {"cycles_per_second",
                      sim.wall_seconds > 0 ? static_cast<double>(sim.simulated_cycles) / sim.wall_seconds : 0.0}};
  if (sim.hdl_widths) j["simulation"]["hdl_build_seconds"] = sim.hdl_build_seconds;
  return j;
}

std::vector<std::string> synthesisMismatches(const nlohmann::json& synth, const stereo::PipelineConfig& config,
                                             const std::string& device) {
  const nlohmann::json none;
  const nlohmann::json& c = synth.contains("config") && synth["config"].is_object() ? synth["config"] : none;
  const auto text = [](const nlohmann::json& v) {
    if (v.is_string()) return v.get<std::string>();
    if (v.is_null()) return std::string("none");
    return v.dump();
  };
  const auto onOff = [](int v) { return v < 0 ? std::string("off") : std::to_string(v); };
  const auto stage = [&](const char* key) {  // the check's N and the median's size; -1 = off
    const nlohmann::json& v = c.is_object() && c.contains(key) ? c[key] : none;
    return v.is_number_integer() ? onOff(v.get<int>()) : text(v);
  };
  const auto field = [&](const char* key) { return c.is_object() && c.contains(key) ? text(c[key]) : "none"; };
  std::vector<std::string> differ;
  const auto compare = [&](const char* name, const std::string& theirs, const std::string& ours) {
    if (theirs != ours) differ.push_back(std::string(name) + " " + theirs + " (this run: " + ours + ")");
  };
  const std::string mode = config.openCvMode() ? "opencv-bm" : "sad";
  compare("mode", field("mode"), mode);
  if (field("mode") == mode && !config.openCvMode()) {  // the SAD mode's stages (another mode is another design)
    compare("cost", field("cost"), config.sad.costName());
    if (field("cost") == "census" && config.sad.census())
      compare("census window", field("census_window"), std::to_string(config.sad.census_window));
    compare("lr-check", stage("lr_check"), onOff(config.sad.lr_check));
    compare("median", stage("median"), onOff(config.sad.median));
    // A netlist without the key is of the box matcher (written before the Verilog twin had SGM).
    const std::string aggregation = c.is_object() && c.contains("aggregation") ? text(c["aggregation"]) : "box";
    compare("aggregation", aggregation, config.sad.aggregationName());
    if (aggregation == "sgm" && config.sad.sgm()) {
      compare("sgm paths", field("sgm_paths"), stereo::sgmPathsName(config.sad.sgm_paths));
      compare("sgm p1", field("sgm_p1"), std::to_string(config.sad.sgm_p1));
      compare("sgm p2", field("sgm_p2"), std::to_string(config.sad.sgm_p2));
    }
    // Likewise without the key there is no hole fill (the Verilog twin has none).
    const std::string fill = c.is_object() && c.contains("hole_fill") ? text(c["hole_fill"]) : "false";
    compare("hole fill", fill, config.sad.holeFill() ? "true" : "false");
  }
  compare("window", field("window"), std::to_string(config.sad.window));
  compare("disparities", field("disparities"), std::to_string(config.sad.disparities));
  compare("parallel units", field("parallel_units"), std::to_string(config.parallel_units));
  compare("max width", field("max_width"), std::to_string(config.max_width));
  const nlohmann::json& d = synth.contains("device") && synth["device"].is_object() ? synth["device"] : none;
  compare("device", d.is_object() && d.contains("name") ? text(d["name"]) : "none", device);
  return differ;
}

nlohmann::json synthesisSummary(const std::string& synth_json, const stereo::PipelineConfig& config,
                                const std::string& device) {
  std::ifstream in(synth_json);
  if (!in) throw stereo::InputError("cannot read synthesis report '" + synth_json + "'");
  const nlohmann::json s = nlohmann::json::parse(in, nullptr, false);
  if (s.is_discarded() || !s.is_object() || s.value("tool", std::string()) != "stereo_synth" ||
      !s.contains("config") || !s.contains("total") || !s.contains("estimate"))
    throw stereo::InputError("'" + synth_json + "' is not a synth.json of stereo_synth");
  const std::vector<std::string> differ = synthesisMismatches(s, config, device);
  if (!differ.empty()) {
    std::string list;
    for (const std::string& d : differ) list += (list.empty() ? "" : ", ") + d;
    throw stereo::ConfigError("synthesis report '" + synth_json + "' is of another design: " + list);
  }
  nlohmann::json out{{"file", synth_json}, {"device", s["device"]["name"]}};
  for (const char* key : {"logic_elements", "logic_elements_packed", "lut_les", "arith_les", "flip_flops",
                          "memory_bits", "m4k_blocks", "multipliers", "fmax_mhz"})
    out[key] = s["total"][key];
  out["estimate_logic_elements"] = s["estimate"]["logic_elements"];
  out["ratio_to_estimate"] = s["estimate"]["ratio"]["logic_elements"];
  out["le_utilisation"] = s["fit"]["synthesis"]["le_utilisation"];
  out["fits"] = s["fit"]["synthesis"]["fits"];
  return out;
}

}  // namespace tb
