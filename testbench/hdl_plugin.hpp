// The interface between the testbench and a Verilated stereo_top (hdl/) compiled into a plugin (a shared object
// per configuration, built on first use by hdl_model.cpp and loaded with dlopen). The plugin and the process
// share one SystemC kernel (libsystemc.so), so the Verilated module binds to the testbench's own signals.
// Both sides compile this header; kAbiVersion changes whenever it does.
#pragma once

#include <cstdint>

#include <systemc>

namespace tb::hdl {

constexpr int kAbiVersion = 3;

// The signals a DUT binds to, named as stereo_top's ports (the same types as rtl::StereoTop's ports).
struct PortSignals {
  sc_core::sc_signal_in_if<bool>* clk;
  sc_core::sc_signal<bool>* reset;
  sc_core::sc_signal<std::uint8_t>* left_data;
  sc_core::sc_signal<bool>* left_valid;
  sc_core::sc_signal<bool>* left_ready;
  sc_core::sc_signal<bool>* left_sop;
  sc_core::sc_signal<bool>* left_eop;
  sc_core::sc_signal<std::uint8_t>* right_data;
  sc_core::sc_signal<bool>* right_valid;
  sc_core::sc_signal<bool>* right_ready;
  sc_core::sc_signal<bool>* right_sop;
  sc_core::sc_signal<bool>* right_eop;
  sc_core::sc_signal<std::uint16_t>* cfg_width;
  sc_core::sc_signal<std::uint16_t>* cfg_height;
  sc_core::sc_signal<std::uint16_t>* disp_data;
  sc_core::sc_signal<bool>* disp_invalid;
  sc_core::sc_signal<bool>* disp_valid;
  sc_core::sc_signal<bool>* disp_ready;
  sc_core::sc_signal<bool>* disp_sop;
  sc_core::sc_signal<bool>* disp_eop;
  sc_core::sc_signal<bool>* status_error;
  sc_core::sc_signal<std::uint8_t>* status_code;
};

// The elaborated stereo_top's parameters and derived widths, read from the Verilated model (its public
// localparams), so a test can hold them against stereo::PipelineConfig.
struct Widths {
  int window, disparities, parallel_units, max_width;
  int cost_bits, column_cost_bits, disparity_bits, column_bits, wta_levels, sweeps, group_bits;
  int pipeline_latency, fifo_depth;
  // Census cost (issue 10): COST (0 SAD, 1 census), CENSUS_WINDOW, ELEMENT_BITS (bufferedPixelBits()),
  // LANE_BITS (pixelCostBits()), CENSUS_RADIUS (c / 2, 0 with SAD).
  int cost, census_window, element_bits, lane_bits, census_radius;
  // Left-right check and median (issue 10): LR_CHECK (N, -1 off), MEDIAN (3, 0 off).
  int lr_check, median;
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
