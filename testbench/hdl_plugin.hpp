// The interface between the testbench and a Verilated stereo_top (hdl/) compiled into a plugin (a shared object
// per configuration, built on first use by hdl_model.cpp and loaded with dlopen). The plugin and the process
// share one SystemC kernel (libsystemc.so), so the Verilated module binds to the testbench's own signals.
// Both sides compile this header; kAbiVersion changes whenever it does.
#pragma once

#include <cstdint>

#include <systemc>

namespace tb::hdl {

constexpr int kAbiVersion = 5;

// The type of the testbench's wires (tb::Wire in dut_wires.hpp, which hdl_cosim.cpp checks): signals without the
// kernel's one-writer check.
template <typename T>
using Signal = sc_core::sc_signal<T, sc_core::SC_UNCHECKED_WRITERS>;

// The signals a DUT binds to, named as stereo_top's ports (the same value types as rtl::StereoTop's ports).
struct PortSignals {
  sc_core::sc_signal_in_if<bool>* clk;
  Signal<bool>* reset;
  Signal<std::uint8_t>* left_data;
  Signal<bool>* left_valid;
  Signal<bool>* left_ready;
  Signal<bool>* left_sop;
  Signal<bool>* left_eop;
  Signal<std::uint8_t>* right_data;
  Signal<bool>* right_valid;
  Signal<bool>* right_ready;
  Signal<bool>* right_sop;
  Signal<bool>* right_eop;
  Signal<std::uint16_t>* cfg_width;
  Signal<std::uint16_t>* cfg_height;
  Signal<std::uint16_t>* disp_data;
  Signal<bool>* disp_invalid;
  Signal<bool>* disp_valid;
  Signal<bool>* disp_ready;
  Signal<bool>* disp_sop;
  Signal<bool>* disp_eop;
  Signal<bool>* status_error;
  Signal<std::uint8_t>* status_code;
};

// The elaborated stereo_top's parameters and derived widths, read from the Verilated model (its public
// localparams), so a test can hold them against stereo::PipelineConfig.
struct Widths {
  int window, disparities, parallel_units, max_width;
  int cost_bits, column_cost_bits, disparity_bits, column_bits, wta_levels, sweeps, group_bits;
  int pipeline_latency, fifo_depth;
  // Census cost: COST (0 SAD, 1 census), CENSUS_WINDOW, ELEMENT_BITS (bufferedPixelBits()),
  // LANE_BITS (pixelCostBits()), CENSUS_RADIUS (c / 2, 0 with SAD).
  int cost, census_window, element_bits, lane_bits, census_radius;
  // Left-right check and median: LR_CHECK (N, -1 off), MEDIAN (3, 0 off).
  int lr_check, median;
  // SGM: AGGREGATION (0 box, 1 sgm), SGM_PATHS (the sgm_path mask), SGM_P1, SGM_P2, SGM_PATH_BITS (sgmPathBits()),
  // AGGREGATED_COST_BITS (aggregatedCostBits()), SGM_MIN_WIDTH (sgmMinWidth()).
  int aggregation, sgm_paths, sgm_p1, sgm_p2, sgm_path_bits, aggregated_cost_bits, sgm_min_width;
};

class Instance {
 public:
  virtual ~Instance() = default;
  virtual sc_core::sc_module& module() = 0;
  virtual Widths widths() const = 0;
};

}  // namespace tb::hdl

// Exported by the plugin: abi is kAbiVersion; name the module's name; ports are bound before it returns.
extern "C" {
typedef tb::hdl::Instance* (*StereoHdlCreateFn)(int abi, const char* name, const tb::hdl::PortSignals* ports);
tb::hdl::Instance* stereo_hdl_create(int abi, const char* name, const tb::hdl::PortSignals* ports);
}
