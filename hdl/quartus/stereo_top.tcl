# Quartus II 13.0sp1 project for stereo_top on a Cyclone II EP2C70 (the last Quartus release with Cyclone II).
# Usage, from this folder:   quartus_sh -t stereo_top.tcl   then   quartus_sh --flow compile stereo_top
# NOT run here (no Quartus on this machine): written from the Quartus II scripting reference, untested.
# The parameters below are the reference configuration; `stereo_synth --quartus-project DIR` (with a run's
# configuration options) writes this script with that configuration's parameters, and the SDC, into DIR.
load_package flow

set hdl_dir [file normalize [file join [file dirname [info script]] ..]]
project_new stereo_top -overwrite

set_global_assignment -name FAMILY "Cyclone II"
set_global_assignment -name DEVICE EP2C70F896C6
set_global_assignment -name TOP_LEVEL_ENTITY stereo_top
# $clog2 and constant functions are Verilog-2005; Quartus reads them in this mode.
set_global_assignment -name VERILOG_INPUT_VERSION SYSTEMVERILOG_2005
set_global_assignment -name SEARCH_PATH $hdl_dir
# The design files: hdl/files.f, the one list every flow reads (one path a line relative to hdl/, `//` comments).
set list [open [file join $hdl_dir files.f] r]
foreach line [split [read $list] "\n"] {
  set f [string trim $line]
  if {$f eq "" || [string match "//*" $f]} continue
  set_global_assignment -name VERILOG_FILE [file join $hdl_dir $f]
}
close $list
set_global_assignment -name SDC_FILE [file join [file dirname [info script]] stereo_top.sdc]

set_parameter -name WINDOW 9
set_parameter -name DISPARITIES 64
set_parameter -name PARALLEL_UNITS 64
set_parameter -name MAX_WIDTH 640
set_parameter -name CENSUS_WINDOW 5
# COST 0/1, CENSUS_WINDOW 3..9, LR_CHECK -1 (off) or N, MEDIAN 0 (off) or 3: the defaults below are off.
set_parameter -name COST 0
set_parameter -name LR_CHECK -1
set_parameter -name MEDIAN 0
# AGGREGATION 0 (box) or 1 (SGM); with SGM, SGM_PATHS (1 L, 2 TL, 4 T, 8 TR), SGM_P1 < SGM_P2: the defaults below are off.
set_parameter -name AGGREGATION 0
set_parameter -name SGM_PATHS 5
set_parameter -name SGM_P1 72
set_parameter -name SGM_P2 288

# Keep the line buffers in M4K blocks and the registers as written (the comparison with the estimate and with
# Yosys assumes no RAM-based shift registers).
set_global_assignment -name AUTO_SHIFT_REGISTER_RECOGNITION OFF
set_global_assignment -name OPTIMIZATION_TECHNIQUE SPEED

project_close
