#include "stereo_top.hpp"

#include "timing.hpp"

namespace rtl {

const stereo::PipelineConfig& StereoTop::validated(const stereo::PipelineConfig& config) {
  config.validate();
  return config;
}

StereoTop::StereoTop(sc_core::sc_module_name name, const stereo::PipelineConfig& config)
    : sc_module(name),
      config_(validated(config)),
      controller("controller", config_, Timing::outputFifoDepth(config_)),
      left_lines("left_lines", config_, Image::kLeft),
      right_lines("right_lines", config_, Image::kRight),
      sad_array("sad_array", config_),
      wta("wta", config_),
      output("output", Timing::outputFifoDepth(config_)) {
  controller.clk(clk);
  controller.reset(reset);
  controller.left_data(left_data);
  controller.left_valid(left_valid);
  controller.left_ready(left_ready);
  controller.left_sop(left_sop);
  controller.left_eop(left_eop);
  controller.right_data(right_data);
  controller.right_valid(right_valid);
  controller.right_ready(right_ready);
  controller.right_sop(right_sop);
  controller.right_eop(right_eop);
  controller.cfg_width(cfg_width);
  controller.cfg_height(cfg_height);
  controller.slot(slot_);
  controller.credit_return(credit_return_);
  controller.output_overflow(output_overflow_);
  controller.status_error(status_error);
  controller.status_code(status_code);

  for (LineBuffer* lb : {&left_lines, &right_lines}) {
    lb->clk(clk);
    lb->reset(reset);
    lb->slot_in(slot_);
  }
  left_lines.column_out(left_column_);
  right_lines.column_out(right_column_);

  sad_array.clk(clk);
  sad_array.reset(reset);
  sad_array.left_column(left_column_);
  sad_array.right_column(right_column_);
  sad_array.costs(costs_);
  CostBeat idle;
  idle.cost.assign(static_cast<std::size_t>(config_.parallel_units), 0);
  costs_.write(idle);

  wta.clk(clk);
  wta.reset(reset);
  wta.costs(costs_);
  wta.winner(winner_);

  output.clk(clk);
  output.reset(reset);
  output.winner(winner_);
  output.disp_data(disp_data);
  output.disp_invalid(disp_invalid);
  output.disp_valid(disp_valid);
  output.disp_ready(disp_ready);
  output.disp_sop(disp_sop);
  output.disp_eop(disp_eop);
  output.credit_return(credit_return_);
  output.overflow(output_overflow_);
}

Footprint StereoTop::footprint() const {
  Footprint f;
  f.line_buffers = left_lines.footprint();
  f.line_buffers += right_lines.footprint();
  f.sad_units = config_.parallel_units;
  f.comparator_nodes = wta.comparatorNodes();
  const long long node_bits = config_.costBits() + config_.disparityBits();
  f.register_bits = sad_array.registerBits() + static_cast<long long>(f.comparator_nodes) * node_bits +
                    static_cast<long long>(output.fifoDepth()) * (config_.disparityBits() + 3);
  return f;
}

void StereoTop::trace(sc_core::sc_trace_file* tf) const {
  const std::string p = name();
  sc_core::sc_trace(tf, clk, p + ".clk");
  sc_core::sc_trace(tf, reset, p + ".reset");
  sc_core::sc_trace(tf, left_data, p + ".left_data");
  sc_core::sc_trace(tf, left_valid, p + ".left_valid");
  sc_core::sc_trace(tf, left_ready, p + ".left_ready");
  sc_core::sc_trace(tf, left_sop, p + ".left_sop");
  sc_core::sc_trace(tf, left_eop, p + ".left_eop");
  sc_core::sc_trace(tf, right_data, p + ".right_data");
  sc_core::sc_trace(tf, right_valid, p + ".right_valid");
  sc_core::sc_trace(tf, right_ready, p + ".right_ready");
  sc_core::sc_trace(tf, right_sop, p + ".right_sop");
  sc_core::sc_trace(tf, right_eop, p + ".right_eop");
  sc_core::sc_trace(tf, cfg_width, p + ".cfg_width");
  sc_core::sc_trace(tf, cfg_height, p + ".cfg_height");
  sc_core::sc_trace(tf, disp_data, p + ".disp_data");
  sc_core::sc_trace(tf, disp_invalid, p + ".disp_invalid");
  sc_core::sc_trace(tf, disp_valid, p + ".disp_valid");
  sc_core::sc_trace(tf, disp_ready, p + ".disp_ready");
  sc_core::sc_trace(tf, disp_sop, p + ".disp_sop");
  sc_core::sc_trace(tf, disp_eop, p + ".disp_eop");
  sc_core::sc_trace(tf, status_error, p + ".status_error");
  sc_trace(tf, slot_.read(), p + ".slot");
  sc_trace(tf, winner_.read(), p + ".winner");
  controller.trace(tf);
  left_lines.trace(tf);
  right_lines.trace(tf);
  wta.trace(tf);
  output.trace(tf);
}

}  // namespace rtl
