// synth.json and synth.md (synth_report.hpp).
#include "synth_report.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

namespace synth {

namespace {

using nlohmann::json;

const char* kTop = "stereo_top";

double fmaxMhz(const Path& p, const DelayModel& d) { return 1000.0 / (d.clock_to_out + p.ns + d.setup); }

json pathJson(const Path& p, const std::string& where, const DelayModel& d) {
  return json{{"ns", p.ns}, {"les", p.les}, {"carry_hops", p.carry_hops}, {"module", where},
              {"fmax_mhz", fmaxMhz(p, d)}};
}

json countsJson(const Counts& c) {
  return json{{"logic_elements", c.logicElements()},
              {"logic_elements_packed", c.logicElementsPacked()},
              {"logic_elements_unpacked", c.logicElementsUnpacked()},
              {"lut_les", c.lut_les},
              {"absorbed_luts", c.absorbed_luts},
              {"arith_les", c.arith_les},
              {"carry_out_les", c.carry_out_les},
              {"flip_flops", c.flip_flops},
              {"packed_flip_flops", c.packed_flip_flops},
              {"memory_bits", c.memory_bits},
              {"m4k_blocks", c.m4k_blocks},
              {"multipliers", c.multipliers}};
}

json resourcesJson(const rtl::Resources& r) {
  return json{{"logic_elements", r.logic_elements}, {"logic_elements_packed", r.packedLowerBound()},
              {"luts", r.luts},                     {"registers", r.registers},
              {"memory_bits", r.memory_bits},       {"m4k_blocks", r.m4k_blocks},
              {"multipliers", r.multipliers}};
}

json ratio(long long synthesised, long long estimated) {
  if (estimated == 0) return nullptr;
  return static_cast<double>(synthesised) / static_cast<double>(estimated);
}

json fitJson(const rtl::DeviceFit& f) {
  return json{{"le_utilisation", f.le_utilisation},
              {"m4k_utilisation", f.m4k_utilisation},
              {"memory_utilisation", f.memory_utilisation},
              {"multiplier_utilisation", f.multiplier_utilisation},
              {"fits", f.fits}};
}

rtl::Resources asResources(const Counts& c, bool packed) {
  rtl::Resources r;
  r.logic_elements = packed ? c.logicElementsPacked() : c.logicElements();
  r.luts = c.logicLes();
  r.registers = c.flip_flops;
  r.memory_bits = c.memory_bits;
  r.m4k_blocks = static_cast<int>(c.m4k_blocks);
  r.multipliers = static_cast<int>(c.multipliers);
  return r;
}

// The deepest path in `module` and everything below it, and the module it lies in.
std::pair<Path, std::string> deepestBelow(const Netlist& n, const std::string& module) {
  const ModuleStats& m = n.modules().at(module);
  std::pair<Path, std::string> worst{m.deepest, m.base_name};
  for (const auto& [child, count] : m.instances) {
    const auto sub = deepestBelow(n, child);
    if (sub.first.ns > worst.first.ns) worst = sub;
  }
  return worst;
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string ratioText(const json& r) { return r.is_null() ? "-" : fmt("%.3f", r.get<double>()); }

}  // namespace

const std::vector<std::pair<std::string, std::vector<std::string>>>& moduleBlocks() {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> kMap{
      {"frame_controller", {"controller"}},
      {"census_transform", {"left_census", "right_census"}},
      {"line_buffer", {"left_lines", "right_lines"}},
      {"sad_array", {"sad_array"}},
      {"window_registers", {"sad_array.window"}},
      {"sad_unit", {"sad_array.unit"}},
      {"wta_tree", {"wta"}},
      {"disparity_output", {"output"}},
      {"sgm_aggregation", {"sgm"}},
      {"sgm_path_unit", {"sgm.path_L", "sgm.path_TL", "sgm.path_T", "sgm.path_TR"}},
      {"lr_check", {"lr_check"}},
      {"median_filter", {"median"}}};
  return kMap;
}

json buildReport(const ReportInput& in) {
  const Netlist& net = *in.netlist;
  const std::map<std::string, long long> occurrences = net.occurrences();

  // Per HDL module: the inclusive counts of every occurrence, the deepest path below it.
  std::map<std::string, Counts> by_module;
  std::map<std::string, long long> instances;
  std::map<std::string, std::pair<Path, std::string>> deepest;
  for (const auto& [name, times] : occurrences) {
    const std::string base = net.modules().at(name).base_name;
    const Counts c = net.inclusive(name);
    for (long long i = 0; i < times; ++i) by_module[base] += c;
    instances[base] += times;
    const auto d = deepestBelow(net, name);
    if (deepest.count(base) == 0 || d.first.ns > deepest[base].first.ns) deepest[base] = d;
  }

  std::map<std::string, const rtl::BlockResources*> blocks;
  for (const rtl::BlockResources& b : in.estimate->blocks) blocks[b.block] = &b;

  json modules = json::object();
  for (const auto& [base, counts] : by_module) {
    json m = countsJson(counts);
    m["instances"] = instances[base];
    m["deepest_path"] = pathJson(deepest[base].first, deepest[base].second, in.delays);
    json est = nullptr;
    if (base == kTop) {
      est = resourcesJson(in.estimate->total);
      est["blocks"] = json::array({"total"});
    } else {
      for (const auto& [module, names] : moduleBlocks()) {
        if (module != base) continue;
        rtl::Resources sum;
        json used = json::array();
        for (const std::string& b : names) {
          const auto it = blocks.find(in.estimate_prefix + "." + b);
          if (it == blocks.end()) continue;
          sum += it->second->resources;
          used.push_back(b);
        }
        if (!used.empty()) {
          est = resourcesJson(sum);
          est["blocks"] = used;
        }
      }
    }
    m["estimate"] = est;
    if (!est.is_null()) {
      m["ratio"] = json{{"logic_elements", ratio(counts.logicElements(), est["logic_elements"])},
                        {"logic_elements_packed", ratio(counts.logicElementsPacked(), est["logic_elements_packed"])},
                        {"flip_flops", ratio(counts.flip_flops, est["registers"])},
                        {"memory_bits", ratio(counts.memory_bits, est["memory_bits"])},
                        {"m4k_blocks", ratio(counts.m4k_blocks, est["m4k_blocks"])}};
    }
    modules[base] = m;
  }

  const Counts total = net.inclusive(net.top());
  const auto worst = deepestBelow(net, net.top());
  json report;
  report["tool"] = "stereo_synth";
  report["command"] = in.command;
  report["config"] = json{{"canonical", in.config.describe()},
                          {"window", in.config.sad.window},
                          {"disparities", in.config.sad.disparities},
                          {"parallel_units", in.config.parallel_units},
                          {"max_width", in.config.max_width},
                          {"mode", "sad"},
                          {"cost_bits", in.config.costBits()},
                          {"column_cost_bits", in.config.columnCostBits()},
                          {"disparity_bits", in.config.disparityBits()},
                          {"cost", in.config.sad.costName()},
                          {"census_window", in.config.sad.census_window},
                          {"lr_check", in.config.sad.lr_check},
                          {"median", in.config.sad.median},
                          {"aggregation", in.config.sad.aggregationName()}};
  if (in.config.sad.sgm()) {
    report["config"]["sgm_paths"] = stereo::sgmPathsName(in.config.sad.sgm_paths);
    report["config"]["sgm_p1"] = in.config.sad.sgm_p1;
    report["config"]["sgm_p2"] = in.config.sad.sgm_p2;
  }
  report["device"] = json{{"name", in.device->name},
                          {"logic_elements", in.device->logic_elements},
                          {"m4k_blocks", in.device->m4k_blocks},
                          {"ram_bits", in.device->ram_bits},
                          {"multipliers", in.device->multipliers}};
  report["yosys"] = json{{"version", in.yosys_version},
                         {"seconds", in.yosys_seconds},
                         {"log", in.log_file},
                         {"netlist", in.netlist_file},
                         {"script", in.script_file}};
  report["delay_model_ns"] = json{{"clock_to_out", in.delays.clock_to_out}, {"setup", in.delays.setup},
                                  {"lut", in.delays.lut},                   {"routing", in.delays.routing},
                                  {"carry", in.delays.carry},               {"carry_to_sum", in.delays.carry_to_sum}};
  report["total"] = countsJson(total);
  report["total"]["deepest_path"] = pathJson(worst.first, worst.second, in.delays);
  report["total"]["fmax_mhz"] = fmaxMhz(worst.first, in.delays);
  report["modules"] = modules;
  report["estimate"] = resourcesJson(in.estimate->total);
  report["estimate"]["ratio"] =
      json{{"logic_elements", ratio(total.logicElements(), in.estimate->total.logic_elements)},
           {"logic_elements_packed", ratio(total.logicElementsPacked(), in.estimate->total.packedLowerBound())},
           {"flip_flops", ratio(total.flip_flops, in.estimate->total.registers)}};
  report["fit"] = json{{"synthesis", fitJson(rtl::Cyclone2::fit(asResources(total, false), *in.device))},
                       {"synthesis_packed", fitJson(rtl::Cyclone2::fit(asResources(total, true), *in.device))},
                       {"estimate", fitJson(rtl::Cyclone2::fit(in.estimate->total, *in.device))}};
  report["unmapped_cells"] = net.unmapped();
  return report;
}

std::string markdownReport(const json& r) {
  std::ostringstream s;
  const json& c = r["config"];
  s << "# Synthesis of stereo_top: " << c["canonical"].get<std::string>() << " on the "
    << r["device"]["name"].get<std::string>() << "\n\n";
  s << "`" << r["command"].get<std::string>() << "`\n\n";
  s << r["yosys"]["version"].get<std::string>() << ", carry-aware flow hdl/synth/cyclone_le.ys, "
    << fmt("%.1f", r["yosys"]["seconds"].get<double>()) << " s. Log: " << r["yosys"]["log"].get<std::string>()
    << ", netlist: " << r["yosys"]["netlist"].get<std::string>() << ".\n\n";
  s << "LEs: *upper* = every LUT and arithmetic LE, plus an LE for each flip-flop that has no LUT of its own to "
       "sit behind (the Cyclone II LE's register takes its own LUT's output); *packed* = max(logic LEs, flip-flops), "
       "as if Quartus packed every lone register with an unrelated LUT. Estimate = rtl_model's StereoTop::estimate() "
       "blocks; ratio = synthesis / estimate (upper).\n\n";
  s << "| module | instances | LUT LEs | arith LEs | flip-flops | LEs packed .. upper | estimate LEs | ratio | "
       "estimate registers | memory bits | M4K (estimate) | multipliers | deepest path | Fmax |\n";
  s << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|\n";
  const auto row = [&](const std::string& name, const json& m, const json& est, const json& rat, const json& path) {
    s << "| " << name << " | " << (m.contains("instances") ? m["instances"].dump() : "1") << " | " << m["lut_les"]
      << " | " << m["arith_les"] << " | " << m["flip_flops"] << " | " << m["logic_elements_packed"] << " .. "
      << m["logic_elements"] << " | " << (est.is_null() ? "-" : est["logic_elements"].dump()) << " | "
      << (rat.is_null() ? "-" : ratioText(rat["logic_elements"])) << " | "
      << (est.is_null() ? "-" : est["registers"].dump()) << " | " << m["memory_bits"] << " | " << m["m4k_blocks"]
      << " (" << (est.is_null() ? "-" : est["m4k_blocks"].dump()) << ") | " << m["multipliers"] << " | "
      << (path["les"].get<int>() == 0
              ? std::string("no logic | - |\n")
              : path["les"].dump() + " LEs (" + path["carry_hops"].dump() + " carry hops), " +
                    fmt("%.1f", path["ns"].get<double>()) + " ns in " + path["module"].get<std::string>() + " | " +
                    fmt("%.0f", path["fmax_mhz"].get<double>()) + " MHz |\n");
  };
  for (auto it = r["modules"].begin(); it != r["modules"].end(); ++it) {
    if (it.key() == kTop) continue;
    const json& m = it.value();
    row(it.key(), m, m["estimate"], m.contains("ratio") ? m["ratio"] : json(nullptr), m["deepest_path"]);
  }
  row("**total**", r["total"], r["estimate"], r["estimate"]["ratio"], r["total"]["deepest_path"]);
  s << "\nModules are counted with everything instantiated below them (sad_array includes its units and window "
       "registers; line_buffer its RAM), over all their instances.\n\n";

  const json& d = r["delay_model_ns"];
  s << "## Fmax estimate\n\n" << fmt("%.0f", r["total"]["fmax_mhz"].get<double>()) << " MHz on the deepest path ("
    << r["total"]["deepest_path"]["les"] << " LEs, " << r["total"]["deepest_path"]["carry_hops"]
    << " of them carry hops). Assumed delays, not a timing model: register clock-to-out " << d["clock_to_out"]
    << " ns and set-up " << d["setup"] << " ns; per LE " << d["lut"] << " ns of LUT plus " << d["routing"]
    << " ns of routing; a carry hop " << d["carry"] << " ns (carry-in to sum " << d["carry_to_sum"]
    << " ns), round figures of the order of a Cyclone II -6 part. Paths are traced within each module; "
       "module ports count as registered (the design registers its block outputs), so a path crossing a module "
       "boundary combinationally would be missed. Quartus' fitter (placement, routing) decides the real figure.\n\n";

  const json& dev = r["device"];
  const auto fitRow = [&](const char* what, const json& f, const json& les) {
    s << "| " << what << " | " << les << " | " << fmt("%.1f %%", 100.0 * f["le_utilisation"].get<double>())
      << " | " << fmt("%.1f %%", 100.0 * f["m4k_utilisation"].get<double>()) << " | "
      << fmt("%.1f %%", 100.0 * f["multiplier_utilisation"].get<double>()) << " | "
      << (f["fits"].get<bool>() ? "yes" : "no") << " |\n";
  };
  s << "## Device fit: " << dev["name"].get<std::string>() << " (" << dev["logic_elements"] << " LEs, "
    << dev["m4k_blocks"] << " M4K, " << dev["multipliers"] << " multipliers)\n\n";
  s << "| figure | LEs | LE use | M4K use | multiplier use | fits |\n|---|---:|---:|---:|---:|---|\n";
  fitRow("synthesis, upper", r["fit"]["synthesis"], r["total"]["logic_elements"]);
  fitRow("synthesis, packed", r["fit"]["synthesis_packed"], r["total"]["logic_elements_packed"]);
  fitRow("estimate", r["fit"]["estimate"], r["estimate"]["logic_elements"]);
  if (!r["unmapped_cells"].empty()) s << "\nCells the counts do not know: " << r["unmapped_cells"].dump() << "\n";
  return s.str();
}

}  // namespace synth
