// Running Yosys from the synthesis tests: the carry-aware flow on a Verilog file, or a plain script, in a scratch
// folder; the netlist parsed.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "netlist_stats.hpp"
#include "stereo/process.hpp"
#include "yosys_flow.hpp"

namespace synthtest {

inline std::filesystem::path sourceDir() {
  const char* dir = std::getenv("STEREO_SOURCE_DIR");
  return dir == nullptr ? std::filesystem::path(STEREO_TEST_SOURCE_DIR) : std::filesystem::path(dir);
}
inline std::filesystem::path fixture(const std::string& name) { return sourceDir() / "tests/synth/fixtures" / name; }
inline std::string synthDir() { return (sourceDir() / "hdl/synth").string(); }

// Yosys on PATH, or "" (the tests then skip: tools/setup.sh installs it).
inline std::string yosysOrEmpty() {
  try {
    return synth::findYosys("");
  } catch (const std::exception&) {
    return "";
  }
}

// A scratch folder in the system's temporary folder, removed when the test is done with it.
struct Scratch : stereo::ScratchDir {
  Scratch() : stereo::ScratchDir(std::filesystem::temp_directory_path(), "stereo_synth_test_") {}
};

// Runs `script` (text) with Yosys in dir; fails the test with Yosys' error when it fails.
inline void runScript(const std::string& yosys, const std::filesystem::path& dir, const std::string& script) {
  std::ofstream(dir / "run.ys") << script;
  const synth::YosysRun run = synth::runYosys(yosys, dir.string(), "run.ys", "yosys.log");
  ASSERT_EQ(run.status, 0) << run.error;
}

inline nlohmann::json readJson(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in, nullptr, false);
}

// The carry-aware flow on Verilog files with top module `top`; returns the parsed netlist JSON.
inline nlohmann::json synthesise(const std::string& yosys, const std::filesystem::path& dir,
                                 const std::vector<std::string>& sources, const std::string& top,
                                 const std::vector<std::pair<std::string, long long>>& parameters = {}) {
  synth::FlowInput in;
  in.sources = sources;
  in.top = top;
  in.parameters = parameters;
  in.synth_dir = synthDir();
  in.netlist = "netlist.json";
  in.stat = "stat.txt";
  runScript(yosys, dir, synth::flowScript(in));
  return readJson(dir / "netlist.json");
}

}  // namespace synthtest
