#include "report_html.hpp"

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include "stereo/html_page.hpp"
#include "stereo/metrics_json.hpp"

namespace tb {

namespace {

using nlohmann::json;

std::string format(const char* fmt, double v) {
  char text[128];
  std::snprintf(text, sizeof text, fmt, v);
  return text;
}

std::string text(const json& j, const char* key, const std::string& otherwise = "") {
  if (!j.contains(key)) return otherwise;
  const json& v = j[key];
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return format("%.4g", v.get<double>());
  return v.dump();
}

// Which model ran and, in lockstep, its verdict: the cycles compared, the divergences and the first of them.
std::string modelVerdict(const json& config, const json& ver) {
  const std::string model = text(config, "model", "systemc");
  if (model == "systemc") return "systemc: the SystemC model";
  if (model == "hdl") return "hdl: the Verilated HDL (hdl/stereo_top.v) in place of the SystemC model";
  if (!ver.contains("lockstep")) return model;
  const json& l = ver["lockstep"];
  const bool diverged = l.contains("first_divergence") && l["first_divergence"].is_object();
  std::string out = "lockstep: " + std::string(diverged ? "FAIL" : "PASS") + " — " + text(l, "compared_cycles") +
                    " cycles compared on every output port of the SystemC model and the Verilated HDL, " +
                    text(l, "divergences") + " divergence(s)";
  if (diverged) {
    const json& f = l["first_divergence"];
    out += "; the first at cycle " + text(f, "cycle") + ", port " + text(f, "port") + ": systemc " +
           text(f, "systemc") + ", hdl " + text(f, "hdl");
  }
  return out;
}

// hardware.synthesis (stereo_synth's netlist of this design) in one line.
std::string synthesisLine(const json& s) {
  return text(s, "logic_elements_packed") + " .. " + text(s, "logic_elements") + " LEs, " + text(s, "flip_flops") +
         " registers, " + text(s, "m4k_blocks") + " M4K blocks, Fmax ~" + format("%.0f", s.value("fmax_mhz", 0.0)) +
         " MHz (assumed delays); " + format("%.1f %%", 100.0 * s.value("le_utilisation", 0.0)) + " of the " +
         text(s, "device") + "'s LEs: " + (s.value("fits", false) ? "fits" : "does NOT fit") + "; " +
         format("%.3f", s.value("ratio_to_estimate", 0.0)) + " x the estimate (" + text(s, "file") + ")";
}

}  // namespace

std::vector<std::string> reportWarnings(const json& report) {
  std::vector<std::string> out;
  if (!report.contains("warnings") || !report["warnings"].is_array()) return out;
  for (const json& w : report["warnings"]) {
    if (w.is_string())
      out.push_back(w.get<std::string>());
    else if (w.is_object() && w.contains("message"))
      out.push_back(w["message"].is_string() ? w["message"].get<std::string>() : w["message"].dump());
    else
      out.push_back(w.dump());
  }
  return out;
}

std::string reportHtml(const HtmlInputs& in) {
  const json& r = *in.report;
  const json& input = r["input"];
  const json& config = r["config"];
  const json& hw = r["hardware"];
  const json& ver = r["verification"];
  stereo::HtmlPage page("stereo_tb report: " + std::filesystem::path(text(input, "left")).filename().string() + " (" +
                        text(input, "width") + " x " + text(input, "height") + ")");

  page.heading("Command");
  page.preformatted(in.command_line);

  page.heading("Summary");
  const bool passed = ver.value("passed", false);
  std::vector<std::pair<std::string, std::string>> summary = {
      {"verification", std::string(passed ? "PASS" : "FAIL") + ": " + text(ver, "compared_pixels") +
                           " pixels compared with the golden model, " + text(ver, "golden_mismatches") + " value and " +
                           text(ver, "validity_mismatches") + " validity mismatches, " + text(ver, "missing_pixels") +
                           " missing, " + std::to_string(ver.value("protocol_violations", json::array()).size()) +
                           " protocol violations"},
      {"input", text(input, "left") + " + " + text(input, "right") + ", " + text(input, "width") + " x " +
                    text(input, "height") + (input.contains("gt") ? ", ground truth " + text(input, "gt") : "")},
      {"configuration", text(config, "canonical") + ", " + text(config, "frames") + " frame(s), seed " +
                            text(config, "seed")},
      {"model", modelVerdict(config, ver)},
      {"frame rate", format("%.1f fps", hw.value("fps", 0.0)) + " at " + text(config, "clock_mhz") + " MHz (target " +
                         text(config, "target_fps") + " fps: " + (hw.value("meets_target", false) ? "met" : "NOT met") +
                         ")"}};
  if (hw.contains("device"))
    summary.push_back({"device", text(hw["device"], "name") + ": " +
                                     (hw["device"].value("fits", false) ? "fits" : "does NOT fit") + " (estimate)"});
  if (hw.contains("synthesis")) summary.push_back({"synthesis", synthesisLine(hw["synthesis"])});
  if (r.contains("accuracy"))
    summary.push_back({"accuracy", format("bad 1 px %.2f %%", 100.0 * r["accuracy"].value("bad1", 0.0)) +
                                       format(", coverage %.1f %% (model)", 100.0 * r["accuracy"].value("coverage", 0.0))});
  const std::vector<std::string> warnings = reportWarnings(r);
  summary.push_back({"warnings", std::to_string(warnings.size())});
  page.facts(summary);

  page.heading("Pictures");
  std::vector<stereo::HtmlPage::Picture> pictures;
  for (const stereo::PictureFile& p : in.pictures) pictures.push_back({p.file, p.caption});
  page.pictures(pictures);
  page.paragraph("Every disparity picture uses one colour scale (the ground truth's range when given, else 0 .. D-1), "
                 "so one colour is one disparity in all of them; the numbers are in disparity.pfm and report.json.");

  page.heading("Accuracy against the ground truth");
  if (r.contains("accuracy")) {
    const json& a = r["accuracy"];
    std::vector<std::pair<std::string, stereo::Metrics>> rows = {
        {"model (" + text(config, "model") + ")", stereo::metricsFromJson(a)}};
    if (a.contains("golden")) rows.push_back({"golden model", stereo::metricsFromJson(a["golden"])});
    if (a.contains("opencv_bm")) rows.push_back({"cv::StereoBM", stereo::metricsFromJson(a["opencv_bm"])});
    if (a.contains("opencv_sgbm")) rows.push_back({"cv::StereoSGBM", stereo::metricsFromJson(a["opencv_sgbm"])});
    page.accuracy(rows);
    if (a.contains("opencv_bm")) page.paragraph("cv::StereoBM: " + text(a["opencv_bm"], "params"));
    if (a.contains("opencv_sgbm")) page.paragraph("cv::StereoSGBM: " + text(a["opencv_sgbm"], "params"));
  } else {
    page.paragraph("no ground truth given (--gt), so no accuracy figures");
  }

  page.heading("Timing against the target");
  const double clock_mhz = config.value("clock_mhz", 50.0);
  const double target_fps = config.value("target_fps", 50.0);
  const double budget = clock_mhz * 1e6 / target_fps;
  page.paragraph("The bars: cycles per frame against the target's budget of " + format("%.0f", budget) +
                 " cycles per frame (" + text(config, "clock_mhz") + " MHz / " + text(config, "target_fps") + " fps); under 100 % meets it.");
  page.bars({{"steady state", static_cast<double>(hw.value("steady_state_cycles_per_frame", 0LL)), budget,
              format("%.1f fps", hw.value("fps", 0.0))},
             {"first frame", static_cast<double>(hw.value("cycles_per_frame", 0LL)), budget,
              "first input to last output"}},
            "cycles");
  page.facts({{"cycles per frame", text(hw, "cycles_per_frame") + " measured, " + text(hw, "cycles_per_frame_formula") +
                                       " by the formula"},
              {"steady state", text(hw, "steady_state_cycles_per_frame") + " measured (" +
                                   text(hw, "steady_state_method") + "), " + text(hw, "steady_state_formula") +
                                   " by the formula"},
              {"latency", text(hw, "latency_cycles") + " cycles measured, " + text(hw, "latency_formula") +
                              " by the formula"},
              {"frame rate", format("%.1f fps", hw.value("fps", 0.0)) + " against the target's " +
                                 text(config, "target_fps") + " fps: " +
                                 (hw.value("meets_target", false) ? "met" : "NOT met")}});

  if (hw.contains("resources") && in.device != nullptr) {
    const json& res = hw["resources"];
    const rtl::Cyclone2Device& d = *in.device;
    page.heading("Resources against the " + d.name + " (estimate)");
    std::vector<stereo::HtmlPage::Bar> totals = {
        {"logic elements", res.value("logic_elements", 0.0), static_cast<double>(d.logic_elements), ""},
        {"M4K blocks", res.value("m4k_blocks", 0.0), static_cast<double>(d.m4k_blocks), ""},
        {"memory bits", res.value("memory_bits", 0.0), static_cast<double>(d.ram_bits), ""},
        {"multipliers", res.value("multipliers", 0.0), static_cast<double>(d.multipliers), ""}};
    // The netlist's figures (stereo_synth, --synthesis) beside the estimate's.
    if (hw.contains("synthesis")) {
      const json& syn = hw["synthesis"];
      totals.insert(totals.begin() + 1, {"logic elements (synthesis)", syn.value("logic_elements", 0.0),
                                         static_cast<double>(d.logic_elements),
                                         "Yosys netlist, upper end of " + text(syn, "logic_elements_packed") + " .. " +
                                             text(syn, "logic_elements")});
      totals.insert(totals.begin() + 3, {"M4K blocks (synthesis)", syn.value("m4k_blocks", 0.0),
                                         static_cast<double>(d.m4k_blocks), ""});
    }
    page.bars(totals, "");
    std::vector<std::pair<std::string, std::string>> figures = {
        {"estimate", text(res, "logic_elements") + " LEs, " + text(res, "registers") + " registers, " +
                         text(res, "m4k_blocks") + " M4K blocks, " + text(res, "multipliers") + " multipliers"}};
    if (hw.contains("synthesis")) figures.push_back({"synthesis", synthesisLine(hw["synthesis"])});
    page.facts(figures);
    page.paragraph("Logic elements per block, against the device's " + std::to_string(d.logic_elements) + ":");
    std::vector<stereo::HtmlPage::Bar> blocks;
    const double total = res.value("logic_elements", 0.0);
    for (const json& b : res.value("blocks", json::array())) {
      const double les = b.value("logic_elements", 0.0);
      std::string label = b.value("block", std::string("?"));
      if (b.value("instances", 1) > 1) label += " x " + std::to_string(b.value("instances", 1));
      if (b.value("detail", false)) label = "  (part) " + label;
      blocks.push_back({label, les, static_cast<double>(d.logic_elements),
                        total > 0 ? format("%.1f %% of the design", 100.0 * les / total) : ""});
    }
    page.bars(blocks, "LEs");
    if (res.contains("not_estimated") && res["not_estimated"].is_array() && !res["not_estimated"].empty()) {
      std::string list;
      for (const json& n : res["not_estimated"]) list += (list.empty() ? "" : ", ") + (n.is_string() ? n.get<std::string>() : n.dump());
      page.paragraph("not estimated: " + list);
    }
  }

  page.heading("Warnings");
  page.warnings(warnings);

  if (r.contains("simulation")) {
    const json& sim = r["simulation"];
    // cv::StereoSGBM's time sits with its accuracy (it runs with ground truth only).
    std::optional<double> sgbm_seconds;
    if (r.contains("accuracy") && r["accuracy"].contains("opencv_sgbm"))
      sgbm_seconds = r["accuracy"]["opencv_sgbm"].value("seconds", 0.0);
    page.heading("Simulation");
    page.facts({{"cycles simulated", text(sim, "simulated_cycles")},
                {"wall time", format("%.2f s", sim.value("wall_seconds", 0.0)) +
                                  format(" (%.0f cycles/s)", sim.value("cycles_per_second", 0.0))},
                {"golden model", format("%.3f s", sim.value("golden_seconds", 0.0))},
                {"cv::StereoBM", sim.contains("opencv_bm_seconds") ? format("%.4f s", sim.value("opencv_bm_seconds", 0.0))
                                                                    : std::string("not run")},
                {"cv::StereoSGBM", sgbm_seconds ? format("%.4f s", *sgbm_seconds) : std::string("not run")}});
  }

  page.heading("Files");
  std::string files;
  for (const std::string& f : in.files) files += (files.empty() ? "" : ", ") + f;
  page.paragraph(files + " (report.json holds every figure; docs/report.md defines them)");
  return page.str();
}

}  // namespace tb
