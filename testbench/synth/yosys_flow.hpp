// Running the carry-aware Cyclone flow (hdl/synth/cyclone_le.ys) with Yosys: the script for a design and its
// parameters, and one Yosys run that leaves its log and JSON netlist in a folder.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace synth {

struct FlowInput {
  std::vector<std::string> sources;       // Verilog files, read in this order
  std::vector<std::string> include_dirs;  // for `include
  std::string top;
  std::vector<std::pair<std::string, long long>> parameters;  // top-level parameter overrides
  std::string synth_dir;  // hdl/synth: cyclone_le.ys, its techmaps and cyclone_cells.v
  std::string netlist;    // where write_json puts the netlist (relative: to the folder Yosys runs in)
  std::string stat;       // where Yosys' own stat report goes
};

// The Yosys script: read the cells and the sources, elaborate top with the parameters, run cyclone_le.ys (its
// @SYNTH_DIR@ replaced by synth_dir), write the statistics and the netlist. Throws stereo::InputError when
// cyclone_le.ys cannot be read.
std::string flowScript(const FlowInput& in);

// The Yosys executable: `explicit_path` when given (it must be executable), else `yosys` on PATH. Throws
// stereo::InputError naming what is missing.
std::string findYosys(const std::string& explicit_path);

struct YosysRun {
  int status = -1;     // exit status (-1: killed by a signal)
  double seconds = 0;  // wall-clock time of the run
  std::string error;   // the first ERROR line of the log, when it failed
  std::string version; // "Yosys 0.23 (git sha1 ...)" from the log
};

// Runs `yosys -q -l log -s script` in folder `dir` (script and log relative to it), its console output to a
// side file that is removed afterwards (the log holds everything); waits for it.
YosysRun runYosys(const std::string& yosys, const std::string& dir, const std::string& script,
                  const std::string& log);

}  // namespace synth
