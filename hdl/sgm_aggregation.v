// sgm_aggregation: semi-global aggregation between sad_array and wta_tree (stereo_top's AGGREGATION = 1), the
// Verilog twin of rtl::SgmAggregation. It takes sad_array's window costs C(p, d), PARALLEL_UNITS per slot in
// D / P groups, and drives a cost bus of the same form carrying the path sum S(p, d) instead, in the same group
// order, every slot's control word SWEEPS + 3 cycles later. wta_tree and lr_check read it unchanged, AGG_BITS wide.
//
// Per pixel, in register stages (edges counted from the one at which the pixel's last group is on costs_i):
//   0. the collect register C(p, 0 .. D - 1) loads group by group; the row paths' memories read column xc + 1
//      (0 after the last column); the stage-0 register takes the slot's centre column and region bits;
//   1. each sgm_path_unit's cells load its L register with L_r(p, .) (the stage-1 register: the pixel's centre);
//   2. the sum register S(p, d) = sum over the paths of L_r(p, d) (an adder_tree per d); the row paths write
//      L_r(p), M_r(p) at column xc; the L path's M register loads (SWEEPS >= 2);
//   3 .. 2 + D / P. the output register takes group g's P sums at edge 3 + g, beside the control word that a
//      delay_line of SWEEPS + 2 stages carried from the input.
// frame_controller issues an emitting pixel's D / P slots back to back, so a pixel's groups are consecutive and
// its sums are in S when they leave; the next pixel's sums load S at the edge its last group leaves (one S
// register suffices).
//
// Parameters: DISPARITIES, PARALLEL_UNITS, SWEEPS = D / P, GROUP_BITS, COST_BITS (C), PATH_BITS (L_r), AGG_BITS
// (S), SGM_PATHS (bit i: path i of stereo::sgm_path::kOrder, L TL T TR), SGM_P1, SGM_P2, MAX_WIDTH, COLUMN_BITS.
// Ports: ctrl_i, costs_i (sad_array's), centre_i and region_i (the slot's SGM fields from frame_controller, through
// a slot_sideband: the centre column xc and the region bits, bit i = q of path i in V, bit 4 = p in V, bit 5 = xc is
// the last column), ctrl_o, costs_o (unit j's sum at [j*AGG_BITS +: AGG_BITS]).
// Latency: SWEEPS + 3 cycles (`STEREO_SGM_AGGREGATION_LATENCY), as rtl::SgmAggregation::latency().
// Assertions (STEREO_ASSERTIONS): a pixel's groups arrive on consecutive slots, group 0 first.
// Reset (synchronous): the delay line, the output control word and the stage registers clear (and the units' L and
// M registers); nothing loads or is written in a reset cycle; the collect, sum and output cost registers keep their
// values, as the model's do.
`include "stereo_assert.vh"
module sgm_aggregation #(
  parameter integer DISPARITIES    = 16,
  parameter integer PARALLEL_UNITS = 16,
  parameter integer SWEEPS         = 1,
  parameter integer GROUP_BITS     = 1,
  parameter integer COST_BITS      = 13,
  parameter integer PATH_BITS      = 14,
  parameter integer AGG_BITS       = 15,
  parameter integer SGM_PATHS      = 5,
  parameter integer SGM_P1         = 72,
  parameter integer SGM_P2         = 288,
  parameter integer MAX_WIDTH      = 128,
  parameter integer COLUMN_BITS    = 7
) (
  input  wire                                clk_i,
  input  wire                                rst_i,
  input  wire [GROUP_BITS+6:0]               ctrl_i,
  input  wire [COST_BITS*PARALLEL_UNITS-1:0] costs_i,
  input  wire [COLUMN_BITS-1:0]              centre_i,
  input  wire [5:0]                          region_i,
  output wire [GROUP_BITS+6:0]               ctrl_o,
  output wire [AGG_BITS*PARALLEL_UNITS-1:0]  costs_o
);

`include "stereo_ctrl.vh"
`include "stereo_latency.vh"

  localparam integer D = DISPARITIES;
  localparam integer P = PARALLEL_UNITS;
  // The block's latency (stereo_latency.vh): its registers give it, the latency tests and stereo_top read it.
  /* verilator lint_off UNUSEDPARAM */
  localparam integer LATENCY /*verilator public*/ = `STEREO_SGM_AGGREGATION_LATENCY(SWEEPS);
  /* verilator lint_on UNUSEDPARAM */
  localparam integer REGION_LAST_COLUMN = 5;  // region_i's bit for xc = W - 1 (bit 4, p in V, is not read here)

  // The enabled paths, numbered 0 .. PATHS - 1 in kOrder's order.
  function integer paths_below(input integer mask, input integer bit_index);
    integer i;
    begin
      paths_below = 0;
      for (i = 0; i < bit_index; i = i + 1) paths_below = paths_below + ((mask >> i) & 1);
    end
  endfunction
  localparam integer PATHS = paths_below(SGM_PATHS, 4);

  wire                  in_work = ctrl_i[CTRL_WORK];
  wire [GROUP_BITS-1:0] in_group = ctrl_i[CTRL_GROUP +: GROUP_BITS];
  localparam integer LAST_GROUP = SWEEPS - 1;
  localparam [GROUP_BITS-1:0] G_LAST = LAST_GROUP[GROUP_BITS-1:0];
  wire in_last = in_work && in_group == G_LAST;

  // Stage 0: the collect register (group g's costs at [g P COST_BITS ...]), loaded on the group's slot; the
  // pixel's centre and region bits with its last group.
  reg [COST_BITS*D-1:0]  collect_q;
  reg                    c_work_q;
  reg [COLUMN_BITS-1:0]  c_centre_q;
  reg [3:0]              c_region_q;
  // Stage 1: the pixel whose L registers load; stage 2 reads its centre (the row memories' write column).
  reg                    p_work_q;
  reg [COLUMN_BITS-1:0]  p_centre_q;
  // Stage 2: S(p, d) at [d*AGG_BITS +: AGG_BITS].
  reg [AGG_BITS*D-1:0]   sum_q;
  // The output register.
  reg [CTRL_BITS-1:0]    ctrl_q;
  reg [AGG_BITS*P-1:0]   costs_q;
  initial costs_q = {(AGG_BITS*P){1'b0}};  // the model's output bus starts at 0 (read before the first work slot)

  genvar gg, gi, gd;
  generate
    for (gg = 0; gg < SWEEPS; gg = gg + 1) begin : g_collect
      localparam [GROUP_BITS-1:0] G = gg;
      always @(posedge clk_i)
        if (!rst_i && in_work && in_group == G) collect_q[gg*P*COST_BITS +: P*COST_BITS] <= costs_i;
    end
  endgenerate
  wire unused_region = region_i[4];

  always @(posedge clk_i) begin
    if (rst_i) begin
      c_work_q   <= 1'b0;
      c_centre_q <= {COLUMN_BITS{1'b0}};
      c_region_q <= 4'd0;
      p_work_q   <= 1'b0;
      p_centre_q <= {COLUMN_BITS{1'b0}};
    end else begin
      c_work_q <= in_last;
      if (in_last) begin
        c_centre_q <= centre_i;
        c_region_q <= region_i[3:0];
      end
      p_work_q   <= c_work_q;
      p_centre_q <= c_centre_q;
    end
  end

  // The row memories read column xc + 1, or 0 after the last column (read every edge; stage 1 takes the word of
  // the pixel's last group).
  wire [COLUMN_BITS-1:0] read_addr = region_i[REGION_LAST_COLUMN] ? {COLUMN_BITS{1'b0}} : centre_i + 1'b1;

  // The path units, their L registers side by side: path k (k-th enabled) at [k*PATH_BITS*D +: PATH_BITS*D].
  wire [PATH_BITS*D*PATHS-1:0] paths;
  generate
    for (gi = 0; gi < 4; gi = gi + 1) begin : g_path
      if (((SGM_PATHS >> gi) & 1) != 0) begin : g_on
        localparam integer K = paths_below(SGM_PATHS, gi);
        sgm_path_unit #(
          .DISPARITIES(D),
          .PATH       (gi),
          .SWEEPS     (SWEEPS),
          .COST_BITS  (COST_BITS),
          .PATH_BITS  (PATH_BITS),
          .P1         (SGM_P1),
          .P2         (SGM_P2),
          .MAX_WIDTH  (MAX_WIDTH),
          .COLUMN_BITS(COLUMN_BITS)
        ) u_path (
          .clk_i       (clk_i),
          .rst_i       (rst_i),
          .read_addr_i (read_addr),
          .load_i      (c_work_q && !rst_i),
          .q_in_i      (c_region_q[gi]),
          .costs_i     (collect_q),
          .store_i     (p_work_q && !rst_i),
          .store_addr_i(p_centre_q),
          .path_o      (paths[K*PATH_BITS*D +: PATH_BITS*D])
        );
      end else begin : g_off
        wire unused_path_region = c_region_q[gi];
      end
    end
  endgenerate

  // Stage 2: per d the sum of the paths' L(d), an adder tree into the S register.
  wire [AGG_BITS*D-1:0] sums;
  generate
    for (gd = 0; gd < D; gd = gd + 1) begin : g_sum
      wire [PATH_BITS*PATHS-1:0] terms;
      for (gi = 0; gi < PATHS; gi = gi + 1) begin : g_term
        assign terms[gi*PATH_BITS +: PATH_BITS] = paths[(gi*D+gd)*PATH_BITS +: PATH_BITS];
      end
      adder_tree #(.INPUTS(PATHS), .IN_BITS(PATH_BITS), .OUT_BITS(AGG_BITS)) u_sum (
        .terms_i(terms),
        .sum_o  (sums[gd*AGG_BITS +: AGG_BITS])
      );
    end
  endgenerate
  always @(posedge clk_i) if (!rst_i && p_work_q) sum_q <= sums;

  // The control word's delay line (SWEEPS + 2 stages) and the output register: the slot leaving takes its group's
  // P sums.
  localparam integer STAGES = SWEEPS + 2;
  wire [CTRL_BITS*STAGES-1:0] taps;
  delay_line #(.WIDTH(CTRL_BITS), .DEPTH(STAGES)) u_ctrl (
    .clk_i (clk_i),
    .rst_i (rst_i),
    .in_i  (ctrl_i),
    .taps_o(taps)
  );
  wire [CTRL_BITS-1:0]  leaving = taps[CTRL_BITS*(STAGES-1) +: CTRL_BITS];
  wire [GROUP_BITS-1:0] leaving_group = leaving[CTRL_GROUP +: GROUP_BITS];
  reg  [AGG_BITS*P-1:0] leaving_sums;
  integer k;
  always @* begin
    leaving_sums = sum_q[0 +: AGG_BITS*P];
    for (k = 1; k < SWEEPS; k = k + 1)
      if (leaving_group == k[GROUP_BITS-1:0]) leaving_sums = sum_q[k*AGG_BITS*P +: AGG_BITS*P];
  end
  always @(posedge clk_i) begin
    if (rst_i) ctrl_q <= {CTRL_BITS{1'b0}};
    else ctrl_q <= leaving;
  end
  always @(posedge clk_i) if (!rst_i && leaving[CTRL_WORK]) costs_q <= leaving_sums;
  wire unused_taps = ^{taps[CTRL_BITS*(STAGES-1)-1:0], leaving_group};

  assign ctrl_o  = ctrl_q;
  assign costs_o = costs_q;

`ifdef STEREO_ASSERTIONS
  // One S register serves a pixel only if its D / P groups arrive on consecutive slots (frame_controller takes an
  // emitting pixel's credit at its first group for that): a group after the first follows its predecessor.
  reg                  prev_work_q;
  reg [GROUP_BITS-1:0] prev_group_q;
  always @(posedge clk_i) begin
    if (rst_i) begin
      prev_work_q  <= 1'b0;
      prev_group_q <= {GROUP_BITS{1'b0}};
    end else begin
      prev_work_q  <= in_work;
      prev_group_q <= in_group;
    end
  end
  always @(posedge clk_i) begin
    if (!rst_i) begin
      `STEREO_ASSUME(!in_work || in_group == {GROUP_BITS{1'b0}} || (prev_work_q && prev_group_q + 1'b1 == in_group), "SGM: a pixel's groups are not on consecutive slots")
    end
  end
`endif

endmodule
