// The plugin's one source file (not part of any CMake target): compiled by hdl_model.cpp together with the
// Verilator output of hdl/ for one configuration into a shared object; see hdl_plugin.hpp.
#include "hdl_plugin.hpp"

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "Vstereo_top.h"
#include "Vstereo_top_stereo_top.h"
#include "verilated.h"

// A failed assertion of the RTL (hdl/stereo_assert.vh: Verilator prints "stereo assertion failed in <instance>:
// <rule>" and calls vl_stop) or a Verilator fatal error ends the process at once with exit status 1, verification
// failed, and a line on stderr: the simulation cannot go on past a broken invariant, and Verilator's own vl_fatal
// would abort (a crash, not a verdict). The plugin is compiled with VL_USER_STOP and VL_USER_FATAL, so these are the
// definitions its verilated.cpp uses.
namespace {
[[noreturn]] void endRun(const char* filename, int linenum, const char* what) {
  std::fflush(stdout);
  std::fprintf(stderr, "stereo_tb: the Verilog twin stopped the run at %s:%d (%s); a failed assertion names its "
                       "instance and rule above: verification failed\n",
               filename != nullptr ? filename : "?", linenum, what);
  std::fflush(stderr);
  std::_Exit(1);
}
}  // namespace

void vl_stop(const char* filename, int linenum, const char* /*hier*/) VL_MT_UNSAFE {
  endRun(filename, linenum, "$stop or a failed assertion");
}

void vl_fatal(const char* filename, int linenum, const char* /*hier*/, const char* msg) VL_MT_UNSAFE {
  endRun(filename, linenum, msg != nullptr ? msg : "fatal error");
}

namespace {

class VerilatedStereoTop final : public tb::hdl::Instance {
 public:
  VerilatedStereoTop(const char* name, const tb::hdl::PortSignals& s) : top_(std::make_unique<Vstereo_top>(name)) {
    Vstereo_top& t = *top_;
    t.clk(*s.clk);
    t.reset(*s.reset);
    t.left_data(*s.left_data);
    t.left_valid(*s.left_valid);
    t.left_ready(*s.left_ready);
    t.left_sop(*s.left_sop);
    t.left_eop(*s.left_eop);
    t.right_data(*s.right_data);
    t.right_valid(*s.right_valid);
    t.right_ready(*s.right_ready);
    t.right_sop(*s.right_sop);
    t.right_eop(*s.right_eop);
    t.cfg_width(*s.cfg_width);
    t.cfg_height(*s.cfg_height);
    t.disp_data(*s.disp_data);
    t.disp_invalid(*s.disp_invalid);
    t.disp_valid(*s.disp_valid);
    t.disp_ready(*s.disp_ready);
    t.disp_sop(*s.disp_sop);
    t.disp_eop(*s.disp_eop);
    t.status_error(*s.status_error);
    t.status_code(*s.status_code);
  }

  sc_core::sc_module& module() override { return *top_; }

  tb::hdl::Widths widths() const override {
    using P = Vstereo_top_stereo_top;
    tb::hdl::Widths w{};
    w.window = static_cast<int>(P::WINDOW);
    w.disparities = static_cast<int>(P::DISPARITIES);
    w.parallel_units = static_cast<int>(P::PARALLEL_UNITS);
    w.max_width = static_cast<int>(P::MAX_WIDTH);
    w.cost_bits = static_cast<int>(P::COST_BITS);
    w.column_cost_bits = static_cast<int>(P::COLUMN_COST_BITS);
    w.disparity_bits = static_cast<int>(P::DISPARITY_BITS);
    w.column_bits = static_cast<int>(P::COLUMN_BITS);
    w.wta_levels = static_cast<int>(P::WTA_LEVELS);
    w.sweeps = static_cast<int>(P::SWEEPS);
    w.group_bits = static_cast<int>(P::GROUP_BITS);
    w.pipeline_latency = static_cast<int>(P::PIPELINE_LATENCY);
    w.fifo_depth = static_cast<int>(P::FIFO_DEPTH);
    w.cost = static_cast<int>(P::COST);
    w.census_window = static_cast<int>(P::CENSUS_WINDOW);
    w.element_bits = static_cast<int>(P::ELEMENT_BITS);
    w.lane_bits = static_cast<int>(P::LANE_BITS);
    w.census_radius = static_cast<int>(P::CENSUS_RADIUS);
    w.lr_check = static_cast<int>(P::LR_CHECK);
    w.median = static_cast<int>(P::MEDIAN);
    w.aggregation = static_cast<int>(P::AGGREGATION);
    w.sgm_paths = static_cast<int>(P::SGM_PATHS);
    w.sgm_p1 = static_cast<int>(P::SGM_P1);
    w.sgm_p2 = static_cast<int>(P::SGM_P2);
    w.sgm_path_bits = static_cast<int>(P::SGM_PATH_BITS);
    w.aggregated_cost_bits = static_cast<int>(P::AGGREGATED_COST_BITS);
    w.sgm_min_width = static_cast<int>(P::SGM_MIN_WIDTH);
    return w;
  }

 private:
  std::unique_ptr<Vstereo_top> top_;
};

}  // namespace

extern "C" tb::hdl::Instance* stereo_hdl_create(int abi, const char* name, const tb::hdl::PortSignals* ports) {
  if (abi != tb::hdl::kAbiVersion || ports == nullptr) return nullptr;
  return new VerilatedStereoTop(name, *ports);
}
