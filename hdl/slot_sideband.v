// slot_sideband: the two slot fields only the delayed-output stages need (lr_check, median_filter), carried beside
// the control word from the frame controller down the datapath: the slot's pixel-valid flag (the pixel whose
// window the slot completes lies in the valid region) and its column (the median's line-buffer address). The
// SystemC model's rtl::Slot carries them in every block's slot register; here they travel in a shift register of
// DEPTH stages (a delay_line) that follows the control word's stages one for one (every block passes its slot on
// every cycle).
//
// Parameters: WIDTH (bits per stage), DEPTH (stages, >= 1).
// Latency: DEPTH cycles. Reset (synchronous): every stage clears, as the slot registers it shadows.
module slot_sideband #(
  parameter integer WIDTH = 11,
  parameter integer DEPTH = 10
) (
  input  wire             clk_i,
  input  wire             rst_i,
  input  wire [WIDTH-1:0] in_i,
  output wire [WIDTH-1:0] out_o
);

  wire [WIDTH*DEPTH-1:0] taps;  // stage k at [k*WIDTH +: WIDTH]; only the last leaves
  wire unused_taps = ^taps;
  delay_line #(.WIDTH(WIDTH), .DEPTH(DEPTH)) u_stages (
    .clk_i (clk_i),
    .rst_i (rst_i),
    .in_i  (in_i),
    .taps_o(taps)
  );
  assign out_o = taps[WIDTH*DEPTH-1 -: WIDTH];

endmodule
