// Every signal between the testbench and a DUT (rtl::StereoTop or the Verilated stereo_top), named as the ports
// they join, and the one place that binds a DUT's ports to them.
//
// They are SC_UNCHECKED_WRITERS signals: the kernel's one-writer check (one output port bound, one process
// writing) ran at every write, about 2.5 % of a simulated cycle's instructions here; each wire has one writer by
// construction: the port bound to it in bindDut() or in the testbench's binding, or (reset) the testbench itself
// between simulation steps.
#pragma once

#include <cstdint>
#include <string>

#include <systemc>

#include "avalon_st.hpp"

namespace tb {

template <typename T>
using Wire = sc_core::sc_signal<T, sc_core::SC_UNCHECKED_WRITERS>;
template <typename Data>
using StreamWires = rtl::AvalonSt<Data, Wire, Wire>;
using DisparityWires = rtl::DisparitySt<Wire, Wire>;

struct DutWires {
  explicit DutWires(const std::string& prefix = "")
      : reset((prefix + "reset").c_str()),
        left(prefix + "left_"),
        right(prefix + "right_"),
        cfg_width((prefix + "cfg_width").c_str()),
        cfg_height((prefix + "cfg_height").c_str()),
        right_cfg_width((prefix + "right_cfg_width").c_str()),
        right_cfg_height((prefix + "right_cfg_height").c_str()),
        disp(prefix + "disp_"),
        status_error((prefix + "status_error").c_str()),
        status_code((prefix + "status_code").c_str()),
        no_flag((prefix + "no_flag").c_str()),
        dut_disp(prefix + "dut_disp_") {}

  Wire<bool> reset;
  StreamWires<std::uint8_t> left, right;  // left_data, left_valid, left_ready, left_sop, left_eop; right_*
  Wire<std::uint16_t> cfg_width, cfg_height;
  Wire<std::uint16_t> right_cfg_width, right_cfg_height;
  DisparityWires disp;  // disp_data, disp_invalid, disp_valid, disp_ready, disp_sop, disp_eop
  Wire<bool> status_error;
  Wire<std::uint8_t> status_code;
  Wire<bool> no_flag;
  // Between the DUT and the testbench's FaultInjector, when a test asks for one (SimOptions::output_fault).
  DisparityWires dut_disp;
};

// Binds a DUT with rtl::StereoTop's ports to `w`, its disparity stream to `disp` (w.disp unless a FaultInjector
// sits between the DUT and the testbench).
template <typename Dut, typename Clock>
void bindDut(Dut& dut, Clock& clk, DutWires& w, DisparityWires& disp) {
  dut.clk(clk);
  dut.reset(w.reset);
  dut.left.bind(w.left);
  dut.right.bind(w.right);
  dut.cfg_width(w.cfg_width);
  dut.cfg_height(w.cfg_height);
  dut.disp.bind(disp);
  dut.status_error(w.status_error);
  dut.status_code(w.status_code);
}
template <typename Dut, typename Clock>
void bindDut(Dut& dut, Clock& clk, DutWires& w) {
  bindDut(dut, clk, w, w.disp);
}

}  // namespace tb
