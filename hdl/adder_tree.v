// adder_tree: the sum of INPUTS unsigned terms of IN_BITS bits as a balanced tree of two-input adders, paired
// level by level (an odd one passes on to the next level), every node OUT_BITS wide: ceil(log2 INPUTS) adder
// levels, no register. sad_unit sums its w lane costs with one and, with census, counts each Hamming lane's
// differing bits with one of 1-bit terms.
//
// Parameters: INPUTS (>= 1), IN_BITS (>= 1), OUT_BITS (>= IN_BITS, wide enough for the sum, which wraps at it).
// Ports: terms_i, term i at [i*IN_BITS +: IN_BITS]; sum_o.
// Latency: combinational. stereo_synth inlines it into its parent (hdl/synth/cyclone_le.ys), so the parent's
// deepest path runs through it and no module boundary splits the sum.
module adder_tree #(
  parameter integer INPUTS   = 9,
  parameter integer IN_BITS  = 8,
  parameter integer OUT_BITS = 12
) (
  input  wire [IN_BITS*INPUTS-1:0] terms_i,
  output wire [OUT_BITS-1:0]       sum_o
);

  // Level t holds ceil(INPUTS / 2^t) values at [t][i]; level LEVELS = clog2(INPUTS) is the sum.
  localparam integer LEVELS = $clog2(INPUTS);
  wire [OUT_BITS-1:0] node [0:LEVELS][0:INPUTS-1] /*verilator split_var*/;
  genvar t, i;
  generate
    for (i = 0; i < INPUTS; i = i + 1) begin : g_leaf
      if (OUT_BITS > IN_BITS) begin : g_extend
        assign node[0][i] = {{(OUT_BITS-IN_BITS){1'b0}}, terms_i[i*IN_BITS +: IN_BITS]};
      end else begin : g_same
        assign node[0][i] = terms_i[i*IN_BITS +: IN_BITS];
      end
    end
    for (t = 1; t <= LEVELS; t = t + 1) begin : g_level
      localparam integer BELOW = (INPUTS + (1 << (t - 1)) - 1) >> (t - 1);
      for (i = 0; i < (BELOW + 1) / 2; i = i + 1) begin : g_node
        if (2 * i + 1 < BELOW) begin : g_add
          assign node[t][i] = node[t-1][2*i] + node[t-1][2*i+1];
        end else begin : g_pass
          assign node[t][i] = node[t-1][2*i];
        end
      end
    end
  endgenerate
  assign sum_o = node[LEVELS][0];

endmodule
