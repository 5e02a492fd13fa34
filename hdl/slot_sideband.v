// slot_sideband: the two slot fields only the delayed-output stages need (lr_check, median_filter), carried beside
// the control word from the frame controller down the datapath: the slot's pixel-valid flag (the pixel whose
// window the slot completes lies in the valid region) and its column (the median's line-buffer address). The
// SystemC model's rtl::Slot carries them in every block's slot register; here they travel in a shift register of
// DEPTH stages that follows the control word's stages one for one (every block passes its slot on every cycle).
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

  reg [WIDTH*DEPTH-1:0] stage_q;  // stage 0 in the low bits
  generate
    if (DEPTH > 1) begin : g_chain
      always @(posedge clk_i) begin
        if (rst_i) stage_q <= {(WIDTH*DEPTH){1'b0}};
        else stage_q <= {stage_q[WIDTH*(DEPTH-1)-1:0], in_i};
      end
    end else begin : g_one
      always @(posedge clk_i) begin
        if (rst_i) stage_q <= {WIDTH{1'b0}};
        else stage_q <= in_i;
      end
    end
  endgenerate
  assign out_o = stage_q[WIDTH*DEPTH-1 -: WIDTH];

endmodule
