// The Verilog twin's design files, leaves first, one path a line relative to this folder; the include folder is
// this folder (stereo_ctrl.vh, stereo_assert.vh). Read by Verilator (-F hdl/files.f), Icarus (-c files.f from
// hdl/), the Quartus project (quartus/stereo_top.tcl), stereo_synth and the plugin build; synth/ holds the Yosys
// flow, not design.
m4k_ram.v
delay_line.v
adder_tree.v
sync_fifo.v
census_transform.v
line_buffer.v
window_registers.v
sad_unit.v
sad_array.v
sgm_path_unit.v
sgm_aggregation.v
wta_tree.v
frame_controller.v
lr_check.v
median_filter.v
slot_sideband.v
disparity_output.v
stereo_top.v
