# Timing constraints for stereo_top on a Cyclone II EP2C70 at 50 MHz (the reference design's clock).
# Written for Quartus II 13.0sp1's TimeQuest; NOT run here (no Quartus on this machine).
create_clock -name clk -period 20.000 [get_ports {clk}]
derive_clock_uncertainty
# The pixel and disparity interfaces are synchronous to clk; without a board, budget half the period to and from
# the pins (a board's constraints replace these).
set_input_delay  -clock clk -max 10.000 [remove_from_collection [all_inputs] [get_ports {clk}]]
set_input_delay  -clock clk -min 0.000  [remove_from_collection [all_inputs] [get_ports {clk}]]
set_output_delay -clock clk -max 10.000 [all_outputs]
set_output_delay -clock clk -min 0.000  [all_outputs]
