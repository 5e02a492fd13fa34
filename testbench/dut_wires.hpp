// Every signal between the testbench and a DUT (rtl::StereoTop or the Verilated stereo_top), named as the ports
// they join, and the one place that binds a DUT's ports to them.
#pragma once

#include <cstdint>
#include <string>

#include <systemc>

namespace tb {

struct DutWires {
  explicit DutWires(const std::string& prefix = "")
      : reset((prefix + "reset").c_str()),
        left_data((prefix + "left_data").c_str()),
        right_data((prefix + "right_data").c_str()),
        left_valid((prefix + "left_valid").c_str()),
        left_ready((prefix + "left_ready").c_str()),
        left_sop((prefix + "left_sop").c_str()),
        left_eop((prefix + "left_eop").c_str()),
        right_valid((prefix + "right_valid").c_str()),
        right_ready((prefix + "right_ready").c_str()),
        right_sop((prefix + "right_sop").c_str()),
        right_eop((prefix + "right_eop").c_str()),
        cfg_width((prefix + "cfg_width").c_str()),
        cfg_height((prefix + "cfg_height").c_str()),
        right_cfg_width((prefix + "right_cfg_width").c_str()),
        right_cfg_height((prefix + "right_cfg_height").c_str()),
        disp_data((prefix + "disp_data").c_str()),
        disp_invalid((prefix + "disp_invalid").c_str()),
        disp_valid((prefix + "disp_valid").c_str()),
        disp_ready((prefix + "disp_ready").c_str()),
        disp_sop((prefix + "disp_sop").c_str()),
        disp_eop((prefix + "disp_eop").c_str()),
        status_error((prefix + "status_error").c_str()),
        status_code((prefix + "status_code").c_str()),
        no_flag((prefix + "no_flag").c_str()),
        dut_disp_data((prefix + "dut_disp_data").c_str()),
        dut_disp_invalid((prefix + "dut_disp_invalid").c_str()),
        dut_disp_valid((prefix + "dut_disp_valid").c_str()),
        dut_disp_ready((prefix + "dut_disp_ready").c_str()),
        dut_disp_sop((prefix + "dut_disp_sop").c_str()),
        dut_disp_eop((prefix + "dut_disp_eop").c_str()) {}

  sc_core::sc_signal<bool> reset;
  sc_core::sc_signal<std::uint8_t> left_data, right_data;
  sc_core::sc_signal<bool> left_valid, left_ready, left_sop, left_eop;
  sc_core::sc_signal<bool> right_valid, right_ready, right_sop, right_eop;
  sc_core::sc_signal<std::uint16_t> cfg_width, cfg_height;
  sc_core::sc_signal<std::uint16_t> right_cfg_width, right_cfg_height;
  sc_core::sc_signal<std::uint16_t> disp_data;
  sc_core::sc_signal<bool> disp_invalid, disp_valid, disp_ready, disp_sop, disp_eop;
  sc_core::sc_signal<bool> status_error;
  sc_core::sc_signal<std::uint8_t> status_code;
  sc_core::sc_signal<bool> no_flag;
  // Between the DUT and the testbench's FaultInjector, when a test asks for one (SimOptions::output_fault).
  sc_core::sc_signal<std::uint16_t> dut_disp_data;
  sc_core::sc_signal<bool> dut_disp_invalid, dut_disp_valid, dut_disp_ready, dut_disp_sop, dut_disp_eop;
};

// Binds a DUT with rtl::StereoTop's ports: inputs (and disp_ready) from `in`, outputs to `out`.
template <typename Dut, typename Clock>
void bindDut(Dut& dut, Clock& clk, DutWires& in, DutWires& out) {
  dut.clk(clk);
  dut.reset(in.reset);
  dut.left_data(in.left_data);
  dut.left_valid(in.left_valid);
  dut.left_ready(out.left_ready);
  dut.left_sop(in.left_sop);
  dut.left_eop(in.left_eop);
  dut.right_data(in.right_data);
  dut.right_valid(in.right_valid);
  dut.right_ready(out.right_ready);
  dut.right_sop(in.right_sop);
  dut.right_eop(in.right_eop);
  dut.cfg_width(in.cfg_width);
  dut.cfg_height(in.cfg_height);
  dut.disp_data(out.disp_data);
  dut.disp_invalid(out.disp_invalid);
  dut.disp_valid(out.disp_valid);
  dut.disp_ready(in.disp_ready);
  dut.disp_sop(out.disp_sop);
  dut.disp_eop(out.disp_eop);
  dut.status_error(out.status_error);
  dut.status_code(out.status_code);
}

}  // namespace tb
