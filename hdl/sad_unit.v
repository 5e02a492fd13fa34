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
// Parameters: WINDOW, GROUPS = DISPARITIES / PARALLEL_UNITS, GROUP_BITS = bitsFor(GROUPS - 1),
// COST_BITS = bitsFor(w^2 255), COLUMN_COST_BITS = bitsFor(w 255).
// Ports: right_i holds the G right columns this unit can read, column g at [g*8*WINDOW +: 8*WINDOW] (right
// column x - (g P + u)); group_i selects one with column_en_i (stage 2); sum_en_i advances the chains (stage 3).
// Latency: 2 cycles (column-cost register, then the window-sum register), within sad_array's 3.
// Reset: the sum and column-cost chains clear (as rtl::SadUnit::clear()).
module sad_unit #(
  parameter integer WINDOW           = 9,
  parameter integer GROUPS           = 1,
  parameter integer GROUP_BITS       = 1,
  parameter integer COST_BITS        = 15,
  parameter integer COLUMN_COST_BITS = 12
) (
  input  wire                       clk_i,
  input  wire                       rst_i,
  input  wire                       column_en_i,
  input  wire [GROUP_BITS-1:0]      group_i,
  input  wire [8*WINDOW-1:0]        left_i,
  input  wire [8*WINDOW*GROUPS-1:0] right_i,
  input  wire                       sum_en_i,
  output wire [COST_BITS-1:0]       cost_o
);

  localparam integer COLUMN = 8 * WINDOW;
  localparam integer HISTORY = GROUPS * WINDOW;

  // Stage 2: select the group's right column, w absolute differences, the adder tree.
  wire [COLUMN-1:0] right_sel;
  generate
    if (GROUPS > 1) begin : g_select
      assign right_sel = right_i[group_i*COLUMN +: COLUMN];
    end else begin : g_direct
      wire unused_group = ^group_i;
      assign right_sel = right_i;
    end
  endgenerate

  reg [COLUMN_COST_BITS-1:0] column_cost_d;
  reg [7:0]                  diff;
  integer                    k;
  always @* begin
    column_cost_d = {COLUMN_COST_BITS{1'b0}};
    for (k = 0; k < WINDOW; k = k + 1) begin
      diff = left_i[8*k +: 8] >= right_sel[8*k +: 8] ? left_i[8*k +: 8] - right_sel[8*k +: 8]
                                                     : right_sel[8*k +: 8] - left_i[8*k +: 8];
      column_cost_d = column_cost_d + {{(COLUMN_COST_BITS-8){1'b0}}, diff};
    end
  end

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
