// stereo_bench --hdl: times the Verilated stereo_top (hdl/) on the same frame as the SystemC model, in the same
// stereo_bench run. SystemC elaborates once per process, so the HDL simulation runs in a child process forked
// before the parent elaborates anything; the child builds the plugin if needed (outside its timers), runs
// tb::runSimulation with Model::kHdl and sends its figures back through a pipe.
#pragma once

#include <vector>

#include "testbench.hpp"

namespace bench {

struct HdlTiming {
  bool passed = false;
  long long simulated_cycles = 0;
  double wall_seconds = 0.0;  // tb::SimResult::wall_seconds: from reset to the end of the run
  double cpu_seconds = 0.0;   // the child's CPU time over the runSimulation call (plugin already loaded)
  double build_seconds = 0.0; // Verilator + compile, when this run built the plugin (else 0)
};

// Throws std::runtime_error when the child fails; stereo::ConfigError when the HDL cannot run the configuration.
HdlTiming timeHdl(const stereo::PipelineConfig& config, const std::vector<tb::Frame>& frames);

}  // namespace bench
