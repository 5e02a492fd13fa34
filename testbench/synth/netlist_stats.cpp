// Counting a Yosys JSON netlist of the carry-aware Cyclone flow (netlist_stats.hpp).
#include "netlist_stats.hpp"

#include <algorithm>
#include <functional>
#include <set>
#include <unordered_map>

#include "m4k_ram.hpp"
#include "stereo/errors.hpp"

namespace synth {

namespace {

using nlohmann::json;

// A bit of a connection: a net number, or a constant ("0", "1", "x", "z") as a negative number.
long long bitId(const json& b) {
  if (b.is_number_integer()) return b.get<long long>();
  return -1;
}

// A parameter: Yosys writes integers as binary digit strings (or as JSON numbers).
long long parameter(const json& cell, const char* name) {
  const json& params = cell.value("parameters", json::object());
  if (!params.contains(name)) throw stereo::InputError(std::string("netlist: a cell lacks parameter ") + name);
  const json& v = params.at(name);
  if (v.is_number_integer()) return v.get<long long>();
  const std::string s = v.get<std::string>();
  long long value = 0;
  for (char c : s) {
    if (c != '0' && c != '1') throw stereo::InputError("netlist: parameter " + std::string(name) + " is not a number");
    value = value * 2 + (c - '0');
  }
  return value;
}

bool isFlipFlop(const std::string& type) {
  if (type.rfind("$_", 0) == 0)
    return type.find("DFF") != std::string::npos || type.find("DLATCH") != std::string::npos ||
           type.rfind("$_SR_", 0) == 0;
  return false;
}

bool isWordFlipFlop(const std::string& type) {
  static const std::set<std::string> kTypes{"$ff",    "$dff",   "$dffe",  "$adff",   "$adffe",
                                            "$aldff", "$aldffe", "$sdff", "$sdffe",  "$sdffce",
                                            "$dffsr", "$dffsre", "$dlatch", "$adlatch", "$dlatchsr", "$sr"};
  return kTypes.count(type) != 0;
}

enum class Kind { kLut, kArith, kCarryOut, kFlipFlop, kMemory, kMultiplier, kInstance, kOther };

struct Cell {
  Kind kind = Kind::kOther;
  const json* body = nullptr;
};

// The timing of one module: arrival time and LEs of the worst path to each net driven by an LE.
class ModuleTiming {
 public:
  ModuleTiming(const std::vector<Cell>& cells, const DelayModel& d) : cells_(cells), d_(d) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const json& c = *cells[i].body;
      const json dirs = c.value("port_directions", json::object());
      for (auto it = c.at("connections").begin(); it != c.at("connections").end(); ++it) {
        if (dirs.value(it.key(), std::string("input")) != "output") continue;
        for (const json& b : it.value()) {
          const long long id = bitId(b);
          if (id >= 0) driver_[id] = Driver{i, it.key()};
        }
      }
    }
  }

  // The worst path ending at any register input, memory or instance port, or module output.
  Path deepest(const json& module) {
    Path worst;
    const auto consider = [&](const json& bits) {
      for (const json& b : bits) {
        const Path p = arrival(bitId(b));
        if (p.ns > worst.ns) worst = p;
      }
    };
    for (const Cell& cell : cells_) {
      if (cell.kind != Kind::kFlipFlop && cell.kind != Kind::kMemory && cell.kind != Kind::kInstance &&
          cell.kind != Kind::kMultiplier)
        continue;
      const json dirs = cell.body->value("port_directions", json::object());
      for (auto it = cell.body->at("connections").begin(); it != cell.body->at("connections").end(); ++it)
        if (dirs.value(it.key(), std::string("input")) == "input") consider(it.value());
    }
    const json ports = module.value("ports", json::object());
    for (auto it = ports.begin(); it != ports.end(); ++it)
      if (it.value().value("direction", std::string()) == "output") consider(it.value().at("bits"));
    return worst;
  }

 private:
  struct Driver {
    std::size_t cell;
    std::string port;
  };

  // Arrival at a net: 0 at registers, memories, instances, module inputs and constants.
  Path arrival(long long bit) {
    if (bit < 0) return Path{};
    const auto known = memo_.find(bit);
    if (known != memo_.end()) return known->second;
    const auto drv = driver_.find(bit);
    if (drv == driver_.end()) return Path{};
    const Cell& cell = cells_[drv->second.cell];
    if (cell.kind != Kind::kLut && cell.kind != Kind::kArith && cell.kind != Kind::kCarryOut) return Path{};
    if (!in_progress_.insert(bit).second) return Path{};  // a combinational loop: cut here
    const json& conn = cell.body->at("connections");
    Path best;
    const auto through_routing = [&](const json& bits, double delay) {
      for (const json& b : bits) {
        Path p = arrival(bitId(b));
        p.ns += d_.routing + delay;
        p.les += 1;
        if (p.ns > best.ns || best.les == 0) best = p;
      }
    };
    const auto through_chain = [&](const json& bits, double delay) {
      for (const json& b : bits) {
        const long long id = bitId(b);
        const bool on_chain = id >= 0 && driver_.count(id) != 0 && cells_[driver_.at(id).cell].kind == Kind::kArith;
        Path p = arrival(id);
        p.ns += (on_chain ? 0.0 : d_.routing) + delay;
        p.les += 1;
        if (on_chain) p.carry_hops += 1;
        if (p.ns > best.ns || best.les == 0) best = p;
      }
    };
    if (cell.kind == Kind::kLut) {
      through_routing(conn.at("A"), d_.lut);
    } else if (cell.kind == Kind::kArith) {
      through_routing(conn.at("A"), d_.lut);
      through_routing(conn.at("B"), d_.lut);
      through_chain(conn.at("CI"), drv->second.port == "CO" ? d_.carry : d_.carry_to_sum);
    } else {
      through_chain(conn.at("CI"), d_.carry_to_sum);
    }
    in_progress_.erase(bit);
    memo_[bit] = best;
    return best;
  }

  const std::vector<Cell>& cells_;
  const DelayModel& d_;
  std::unordered_map<long long, Driver> driver_;
  std::unordered_map<long long, Path> memo_;
  std::set<long long> in_progress_;
};

}  // namespace

Counts& Counts::operator+=(const Counts& o) {
  lut_les += o.lut_les;
  absorbed_luts += o.absorbed_luts;
  arith_les += o.arith_les;
  carry_out_les += o.carry_out_les;
  flip_flops += o.flip_flops;
  packed_flip_flops += o.packed_flip_flops;
  memory_bits += o.memory_bits;
  m4k_blocks += o.m4k_blocks;
  multipliers += o.multipliers;
  return *this;
}

std::string Netlist::baseName(const std::string& yosys_name) {
  static const std::string kPrefix = "$paramod";
  if (yosys_name.rfind(kPrefix, 0) != 0) return yosys_name.empty() || yosys_name[0] != '\\' ? yosys_name : yosys_name.substr(1);
  const std::size_t start = yosys_name.find('\\');
  if (start == std::string::npos) return yosys_name;
  const std::size_t end = yosys_name.find('\\', start + 1);
  return yosys_name.substr(start + 1, end == std::string::npos ? std::string::npos : end - start - 1);
}

Netlist::Netlist(const json& netlist, const std::string& top, const DelayModel& delays) : top_(top) {
  if (!netlist.is_object() || !netlist.contains("modules") || !netlist.at("modules").is_object())
    throw stereo::InputError("netlist: not a Yosys JSON netlist (no \"modules\")");
  const json& modules = netlist.at("modules");
  std::set<std::string> defined;
  for (auto it = modules.begin(); it != modules.end(); ++it) {
    const json& attrs = it.value().value("attributes", json::object());
    if (!attrs.contains("blackbox")) defined.insert(it.key());
  }
  if (defined.count(top) == 0) throw stereo::InputError("netlist: no module '" + top + "'");

  for (const std::string& name : defined) {
    const json& module = modules.at(name);
    ModuleStats stats;
    stats.name = name;
    stats.base_name = baseName(name);
    std::vector<Cell> cells;
    std::set<std::string> unmapped;
    static const json kNone = json::object();
    const json& module_cells = module.contains("cells") ? module.at("cells") : kNone;
    for (auto it = module_cells.begin(); it != module_cells.end(); ++it) {
      const json& c = it.value();
      const std::string type = c.at("type").get<std::string>();
      Cell cell;
      cell.body = &c;
      if (type == "$lut") {
        cell.kind = Kind::kLut;
        ++stats.own.lut_les;
      } else if (type == "cyc_le_arith") {
        cell.kind = Kind::kArith;
        ++stats.own.arith_les;
      } else if (type == "cyc_le_carry_out") {
        cell.kind = Kind::kCarryOut;
        ++stats.own.arith_les;
        ++stats.own.carry_out_les;
      } else if (isFlipFlop(type)) {
        cell.kind = Kind::kFlipFlop;
        ++stats.own.flip_flops;
      } else if (isWordFlipFlop(type)) {
        cell.kind = Kind::kFlipFlop;
        stats.own.flip_flops += parameter(c, "WIDTH");
      } else if (type == "$mem" || type == "$mem_v2") {
        cell.kind = Kind::kMemory;
        const long long size = parameter(c, "SIZE"), width = parameter(c, "WIDTH");
        const rtl::MemoryFootprint f = rtl::packIntoM4k(static_cast<int>(size), static_cast<int>(width));
        stats.own.memory_bits += f.bits;
        stats.own.m4k_blocks += f.m4k_blocks;
      } else if (type == "cyc_mult18") {
        cell.kind = Kind::kMultiplier;
        stats.own.multipliers += ((parameter(c, "A_WIDTH") + 17) / 18) * ((parameter(c, "B_WIDTH") + 17) / 18);
      } else if (defined.count(type) != 0) {
        cell.kind = Kind::kInstance;
        ++stats.instances[type];
      } else {
        unmapped.insert(type);
      }
      cells.push_back(cell);
    }
    stats.unmapped.assign(unmapped.begin(), unmapped.end());

    // LUTs absorbed into the arithmetic LE they alone feed (see netlist_stats.hpp).
    std::unordered_map<long long, int> fanout;  // net -> cell input pins and module outputs it drives
    std::unordered_map<long long, std::size_t> lut_output;  // net -> the $lut driving it
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const json dirs = cells[i].body->value("port_directions", json::object());
      const json& conn = cells[i].body->at("connections");
      for (auto it = conn.begin(); it != conn.end(); ++it) {
        const bool output = dirs.value(it.key(), std::string("input")) == "output";
        for (const json& b : it.value()) {
          if (bitId(b) < 0) continue;
          if (!output) ++fanout[bitId(b)];
          else if (cells[i].kind == Kind::kLut) lut_output[bitId(b)] = i;
        }
      }
    }
    const json ports = module.value("ports", json::object());
    for (auto it = ports.begin(); it != ports.end(); ++it)
      if (it.value().value("direction", std::string()) != "input")
        for (const json& b : it.value().at("bits"))
          if (bitId(b) >= 0) ++fanout[bitId(b)];
    std::set<std::size_t> absorbed;
    for (const Cell& cell : cells) {
      if (cell.kind != Kind::kArith) continue;
      const json& conn = cell.body->at("connections");
      std::set<long long> signals;
      std::vector<std::size_t> folded;
      for (const char* port : {"A", "B"}) {
        const long long bit = bitId(conn.at(port).at(0));
        if (bit < 0) continue;
        const auto lut = lut_output.find(bit);
        if (lut != lut_output.end() && fanout[bit] == 1 && absorbed.count(lut->second) == 0) {
          folded.push_back(lut->second);
          for (const json& in : cells[lut->second].body->at("connections").at("A"))
            if (bitId(in) >= 0) signals.insert(bitId(in));
        } else {
          signals.insert(bit);
        }
      }
      if (!folded.empty() && signals.size() <= 2)
        for (std::size_t l : folded) absorbed.insert(l);
    }
    stats.own.absorbed_luts = static_cast<long long>(absorbed.size());
    stats.own.lut_les -= stats.own.absorbed_luts;

    // Register packing within the LE: a flip-flop whose D is the output of a LUT or an arithmetic LE sits in that
    // LE (one flip-flop per LE); others take an LE of their own.
    std::unordered_map<long long, std::size_t> le_output;  // net -> the LE driving it
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (cells[i].kind != Kind::kLut && cells[i].kind != Kind::kArith && cells[i].kind != Kind::kCarryOut) continue;
      if (absorbed.count(i) != 0) continue;
      const json& conn = cells[i].body->at("connections");
      const char* out = cells[i].kind == Kind::kLut ? "Y" : (cells[i].kind == Kind::kArith ? "S" : "O");
      if (!conn.contains(out)) continue;
      for (const json& b : conn.at(out))
        if (bitId(b) >= 0) le_output[bitId(b)] = i;
    }
    std::set<std::size_t> hosting;
    for (const Cell& cell : cells) {
      if (cell.kind != Kind::kFlipFlop) continue;
      const json& conn = cell.body->at("connections");
      if (!conn.contains("D")) continue;
      for (const json& b : conn.at("D")) {
        const auto drv = le_output.find(bitId(b));
        if (drv != le_output.end() && hosting.insert(drv->second).second) ++stats.own.packed_flip_flops;
      }
    }
    ModuleTiming timing(cells, delays);
    stats.deepest = timing.deepest(module);
    modules_.emplace(name, std::move(stats));
  }
}

Counts Netlist::inclusive(const std::string& module) const {
  const ModuleStats& m = modules_.at(module);
  Counts c = m.own;
  for (const auto& [child, n] : m.instances) {
    const Counts sub = inclusive(child);
    for (int i = 0; i < n; ++i) c += sub;
  }
  return c;
}

std::map<std::string, long long> Netlist::occurrences() const {
  std::map<std::string, long long> count;
  const std::function<void(const std::string&, long long)> walk = [&](const std::string& m, long long times) {
    count[m] += times;
    for (const auto& [child, n] : modules_.at(m).instances) walk(child, times * n);
  };
  walk(top_, 1);
  return count;
}

std::vector<std::string> Netlist::unmapped() const {
  std::set<std::string> all;
  for (const auto& [name, times] : occurrences())
    for (const std::string& t : modules_.at(name).unmapped) all.insert(t);
  return {all.begin(), all.end()};
}

}  // namespace synth
