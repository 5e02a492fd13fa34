// sad_unit: one physical SAD unit. In each work slot it evaluates one disparity d = g P + u (u its index, g the
// slot's group) in the incremental column-sum form:
//   column cost C_d(x) = sum over the w rows of |L(x, row) - R(x - d, row)|
//   window cost S_d(x) = S_d(x - 1) + C_d(x) - C_d(x - w)
// which is the full w x w SAD of the window centred on column x - r.
//
// State: groups are served strictly in turn (0, 1, .., G - 1 for every pixel, G = DISPARITIES / PARALLEL_UNITS),
// so the G window sums form one G-deep shift chain and the column costs one (G w)-deep shift chain, both
// advancing with each work slot: the chain's far end is always the current group's sum and the column cost that
// leaves its window. No address counters and no read multiplexers. The sums wrap at COST_BITS; every chain
// position keeps sum = (sum of the column costs of its class) mod 2^COST_BITS, so a window sum is exact once
// its group has seen w columns.
//
// The one cost parameter COST picks the w lanes: 0 (SAD) |L - R| of 8-bit pixels; 1 (census) the Hamming distance
// of two census vectors of ELEMENT_BITS = c^2 - 1 bits (XOR, then a popcount of LANE_BITS = bitsFor(c^2 - 1)).
// Everything after the lanes is the same, at the widths stereo::PipelineConfig gives for the cost.
//
// Parameters: WINDOW, GROUPS = DISPARITIES / PARALLEL_UNITS, GROUP_BITS = bitsFor(GROUPS - 1),
// COST_BITS = bitsFor(w^2 m), COLUMN_COST_BITS = bitsFor(w m) (m = 255, or c^2 - 1 with census), COST,
// ELEMENT_BITS (8, or c^2 - 1), LANE_BITS (8, or bitsFor(c^2 - 1)).
// Ports: right_i holds the G right columns this unit can read, column g at [g*COLUMN +: COLUMN] (right
// column x - (g P + u)); group_i selects one with column_en_i (stage 2); sum_en_i advances the chains (stage 3).
// Latency: 2 cycles (column-cost register, then the window-sum register), within sad_array's 3.
// Reset: the sum and column-cost chains clear (as rtl::SadUnit::clear()).
module sad_unit #(
  parameter integer WINDOW           = 9,
  parameter integer GROUPS           = 1,
  parameter integer GROUP_BITS       = 1,
  parameter integer COST_BITS        = 15,
  parameter integer COLUMN_COST_BITS = 12,
  parameter integer COST             = 0,
  parameter integer ELEMENT_BITS     = 8,
  parameter integer LANE_BITS        = 8
) (
  input  wire                       clk_i,
  input  wire                       rst_i,
  input  wire                       column_en_i,
  input  wire [GROUP_BITS-1:0]      group_i,
  input  wire [ELEMENT_BITS*WINDOW-1:0]        left_i,
  input  wire [ELEMENT_BITS*WINDOW*GROUPS-1:0] right_i,
  input  wire                       sum_en_i,
  output wire [COST_BITS-1:0]       cost_o
);

  localparam integer E = ELEMENT_BITS;
  localparam integer COLUMN = E * WINDOW;
  localparam integer HISTORY = GROUPS * WINDOW;

  // Stage 2: select the group's right column, w absolute differences, the adder tree.
  wire [COLUMN-1:0] right_sel;
  generate
    if (GROUPS > 1) begin : g_select
      // A G:1 multiplexer (a case over the groups; an indexed part-select would become a barrel shifter).
      reg [COLUMN-1:0] selected;
      integer g;
      always @* begin
        selected = right_i[0 +: COLUMN];
        for (g = 1; g < GROUPS; g = g + 1)
          if (group_i == g[GROUP_BITS-1:0]) selected = right_i[g*COLUMN +: COLUMN];
      end
      assign right_sel = selected;
    end else begin : g_direct
      wire unused_group = ^group_i;
      assign right_sel = right_i;
    end
  endgenerate

  // The w lanes, lane k on row k: for SAD |L - R| as one subtraction whose borrow is the sign, then the
  // conditional two's complement (d ^ s) + s; for census the ones of L ^ R counted by an adder tree of the bits.
  wire [LANE_BITS*WINDOW-1:0] lane_cost;
  genvar k;
  generate
    for (k = 0; k < WINDOW; k = k + 1) begin : g_lane
      if (COST == 0) begin : g_abs
        wire [8:0] d = {1'b0, left_i[E*k +: 8]} - {1'b0, right_sel[E*k +: 8]};
        assign lane_cost[LANE_BITS*k +: LANE_BITS] = (d[7:0] ^ {8{d[8]}}) + {7'd0, d[8]};
      end else begin : g_hamming
        adder_tree #(
          .INPUTS  (E),
          .IN_BITS (1),
          .OUT_BITS(LANE_BITS)
        ) u_popcount (
          .terms_i(left_i[E*k +: E] ^ right_sel[E*k +: E]),
          .sum_o  (lane_cost[LANE_BITS*k +: LANE_BITS])
        );
      end
    end
  endgenerate
  // The column cost: the w lane costs summed by an adder tree.
  wire [COLUMN_COST_BITS-1:0] column_cost_d;
  adder_tree #(
    .INPUTS  (WINDOW),
    .IN_BITS (LANE_BITS),
    .OUT_BITS(COLUMN_COST_BITS)
  ) u_column_sum (
    .terms_i(lane_cost),
    .sum_o  (column_cost_d)
  );

  reg [COLUMN_COST_BITS-1:0] column_cost_q;
  always @(posedge clk_i) begin
    if (column_en_i) column_cost_q <= column_cost_d;
  end

  // Stage 3: S + C(x) - C(x - w) from the far ends of the chains.
  reg  [COST_BITS*GROUPS-1:0]          sum_q;
  reg  [COLUMN_COST_BITS*HISTORY-1:0]  history_q;
  wire [COST_BITS-1:0]        sum_far   = sum_q[COST_BITS*GROUPS-1 -: COST_BITS];
  wire [COLUMN_COST_BITS-1:0] leaving   = history_q[COLUMN_COST_BITS*HISTORY-1 -: COLUMN_COST_BITS];
  wire [COST_BITS-1:0]        sum_d     = sum_far + {{(COST_BITS-COLUMN_COST_BITS){1'b0}}, column_cost_q}
                                                  - {{(COST_BITS-COLUMN_COST_BITS){1'b0}}, leaving};

  generate
    if (GROUPS > 1) begin : g_sum_chain
      always @(posedge clk_i) begin
        if (rst_i) sum_q <= {COST_BITS*GROUPS{1'b0}};
        else if (sum_en_i) sum_q <= {sum_q[COST_BITS*(GROUPS-1)-1:0], sum_d};
      end
    end else begin : g_sum_register
      always @(posedge clk_i) begin
        if (rst_i) sum_q <= {COST_BITS{1'b0}};
        else if (sum_en_i) sum_q <= sum_d;
      end
    end
  endgenerate

  always @(posedge clk_i) begin
    if (rst_i) history_q <= {COLUMN_COST_BITS*HISTORY{1'b0}};
    else if (sum_en_i) history_q <= {history_q[COLUMN_COST_BITS*(HISTORY-1)-1:0], column_cost_q};
  end

  // The newest chain entry is the window-sum register of the group just evaluated.
  assign cost_o = sum_q[COST_BITS-1:0];

endmodule
