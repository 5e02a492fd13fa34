// delay_line: a WIDTH-bit signal through DEPTH register stages, every stage visible. The slot's control word
// takes one through each block's stages (line_buffer, census_transform, sad_array), and slot_sideband's fields
// one beside it (every block passes its slot on every cycle, so a fixed delay follows it exactly).
//
// Parameters: WIDTH (bits per stage), DEPTH (stages, >= 1).
// Ports: in_i; taps_o, stage k (in_i of k + 1 edges before) at [k*WIDTH +: WIDTH], the last stage at the top.
// Latency: DEPTH cycles to the last stage. Reset (synchronous): every stage clears, as the slot registers it
// stands for.
module delay_line #(
  parameter integer WIDTH = 8,
  parameter integer DEPTH = 3
) (
  input  wire                   clk_i,
  input  wire                   rst_i,
  input  wire [WIDTH-1:0]       in_i,
  output wire [WIDTH*DEPTH-1:0] taps_o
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
  assign taps_o = stage_q;

endmodule
