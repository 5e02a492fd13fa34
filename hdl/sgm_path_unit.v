// sgm_path_unit: one path r of the semi-global aggregation (sgm_aggregation has one per enabled path), the Verilog
// twin of rtl::SgmPathUnit. Per pixel p, with q = p - r, its D path cells compute at once
//   L_r(p, d) = C(p, d) + min(L_r(q, d), L_r(q, d - 1) + P1, L_r(q, d + 1) + P1, M_r(q) + P2) - M_r(q)
// (L_r(p, d) = C(p, d) when q lies outside the valid region: q_in_i low; the d - 1 / d + 1 terms left out at the
// ends of [0, D)) into the path register L, and M_r = min over d of L_r is a balanced tree of D - 1 comparators.
// Every value is PATH_BITS = bitsFor(maxCost + P2) wide, the cells' intermediate sums one bit wider: nothing
// saturates (0 <= L_r <= maxCost + P2, stereo/sad_config.hpp).
//
// Where L_r(q) comes from:
// - PATH 0 (L, q the previous pixel of the row): the path register itself. With SWEEPS = D / P = 1 a one-cycle
//   loop, L register -> min tree -> cells -> L register; with SWEEPS >= 2 an M register after the min tree splits
//   it (M loads at store_i, the edge after L; the next pixel's cells run SWEEPS >= 2 edges after L).
// - PATH 1, 2, 3 (TL, T, TR: q in the row above): an m4k_ram of MAX_WIDTH words, one per column, each
//   {M_r, L_r(D - 1) .. L_r(0)}, (D + 1) PATH_BITS bits. The RAM reads read_addr_i (column xc + 1, or 0 after the
//   last column) at the pixel's last group (stage 0; it reads every edge, and its output register holds that
//   word at stage 1); store_i writes L_r(p), M_r(p) at column store_addr_i = xc two edges later (stage 2). TR
//   takes the RAM's output register, T one word register after it, TL two (loaded at load_i, so each holds the
//   word of the pixel one or two before). A read never meets a word its own row has overwritten as long as
//   (W - 1) D / P >= 3 (stereo::PipelineConfig::sgmMinWidth(); frame_controller refuses narrower frames).
//
// Parameters: DISPARITIES (D), PATH (0 L, 1 TL, 2 T, 3 TR: the bit index of stereo::sgm_path::kOrder), SWEEPS (D /
// P), COST_BITS (the window cost C), PATH_BITS, P1 < P2 (the penalties), MAX_WIDTH, COLUMN_BITS.
// Ports: read_addr_i (stage 0), load_i with q_in_i and costs_i (stage 1: C(p, d) at [d*COST_BITS +: COST_BITS]),
// store_i with store_addr_i (stage 2), path_o (the L register, L_r(p, d) at [d*PATH_BITS +: PATH_BITS]).
// Latency: part of sgm_aggregation's (the L register loads at stage 1). Reset (synchronous): the L and M registers
// clear, as rtl::SgmPathUnit::clear() (q_in_i is low for a frame's first pixels, so nothing reads them before they
// load); the RAM and the word registers keep their words (the region bits make stale ones unreachable).
module sgm_path_unit #(
  parameter integer DISPARITIES = 16,
  parameter integer PATH        = 0,
  parameter integer SWEEPS      = 1,
  parameter integer COST_BITS   = 13,
  parameter integer PATH_BITS   = 14,
  parameter integer P1          = 72,
  parameter integer P2          = 288,
  parameter integer MAX_WIDTH   = 128,
  parameter integer COLUMN_BITS = 7
) (
  input  wire                             clk_i,
  input  wire                             rst_i,
  input  wire [COLUMN_BITS-1:0]           read_addr_i,
  input  wire                             load_i,
  input  wire                             q_in_i,
  input  wire [COST_BITS*DISPARITIES-1:0] costs_i,
  input  wire                             store_i,
  input  wire [COLUMN_BITS-1:0]           store_addr_i,
  output wire [PATH_BITS*DISPARITIES-1:0] path_o
);

  localparam integer D     = DISPARITIES;
  localparam integer B     = PATH_BITS;
  localparam integer WIDE  = PATH_BITS + 1;  // L(q) + P1 and M(q) + P2 reach maxCost + 2 P2 < 2^(B + 1)
  localparam integer WORD  = (D + 1) * B;    // a row path's memory word {M, L(D - 1) .. L(0)}
  localparam integer ROW   = PATH != 0 ? 1 : 0;
  localparam integer M_REG = PATH == 0 && SWEEPS >= 2 ? 1 : 0;
  localparam [WIDE-1:0] P1_W = P1[WIDE-1:0];
  localparam [WIDE-1:0] P2_W = P2[WIDE-1:0];

  // The smallest of D values of B bits, a balanced tree level by level (as adder_tree's function form: level
  // t + 1's value i is the smaller of level t's values 2i and 2i + 1, an odd last one passing on).
  localparam integer LEVELS = $clog2(D);
  function [B-1:0] minimum(input [B*D-1:0] v);
    reg [B*D-1:0] node;
    integer t, i;
    begin
      node = v;
      for (t = 0; t < LEVELS; t = t + 1)
        for (i = 0; 2 * i < (D + (1 << t) - 1) >> t; i = i + 1)
          if (2 * i + 1 < (D + (1 << t) - 1) >> t && node[(2*i+1)*B +: B] < node[2*i*B +: B])
            node[i*B +: B] = node[(2*i+1)*B +: B];
          else
            node[i*B +: B] = node[2*i*B +: B];
      minimum = node[0 +: B];
    end
  endfunction

  reg  [B*D-1:0] l_q;      // the path register L_r(p)
  wire [B*D-1:0] prev;     // L_r(q, 0 .. D - 1)
  wire [B-1:0]   prev_min; // M_r(q)
  wire [B-1:0]   l_min = minimum(l_q);

  generate
    if (ROW == 0) begin : g_left
      assign prev = l_q;
      if (M_REG != 0) begin : g_m_register
        reg [B-1:0] m_q;
        always @(posedge clk_i) begin
          if (rst_i) m_q <= {B{1'b0}};
          else if (store_i) m_q <= l_min;
        end
        assign prev_min = m_q;
      end else begin : g_loop
        assign prev_min = l_min;  // the one-cycle loop
        wire unused_store = store_i;
      end
      wire unused_row = ^{read_addr_i, store_addr_i};
    end else begin : g_row
      // The memory and the word registers after its output: TR reads the output itself, T one word back, TL two.
      localparam integer OFFSET = 1 - (PATH == 3 ? 1 : PATH == 2 ? 0 : -1);  // 1 - dx
      wire [WORD-1:0] q;
      m4k_ram #(.DEPTH(MAX_WIDTH), .WIDTH(WORD), .ADDR_BITS(COLUMN_BITS)) u_row (
        .clk_i  (clk_i),
        .we_i   (store_i),
        .waddr_i(store_addr_i),
        .wdata_i({l_min, l_q}),
        .raddr_i(read_addr_i),
        .q_o    (q)
      );
      wire [WORD-1:0] word;
      if (OFFSET == 0) begin : g_tr
        assign word = q;
      end else if (OFFSET == 1) begin : g_t
        reg [WORD-1:0] word_q;  // the RAM's output one pixel back
        always @(posedge clk_i) if (load_i) word_q <= q;
        assign word = word_q;
      end else begin : g_tl
        reg [WORD-1:0] word_q, word2_q;  // one and two pixels back
        always @(posedge clk_i) begin
          if (load_i) begin
            word_q  <= q;
            word2_q <= word_q;
          end
        end
        assign word = word2_q;
      end
      assign prev     = word[0 +: B*D];
      assign prev_min = word[B*D +: B];
    end
  endgenerate

  // The D cells: L(p, d) = C(p, d) + min(L(q, d), L(q, d -/+ 1) + P1, M(q) + P2) - M(q), in WIDE bits.
  wire [WIDE-1:0] prev_min_w = {1'b0, prev_min};
  wire [WIDE-1:0] jump = prev_min_w + P2_W;
  wire [B*D-1:0]  cells;
  genvar d;
  generate
    for (d = 0; d < D; d = d + 1) begin : g_cell
      wire [WIDE-1:0] same = {1'b0, prev[d*B +: B]};
      wire [WIDE-1:0] lower, higher;  // L(q, d - 1) + P1, L(q, d + 1) + P1, or the other term at an end
      if (d > 0) begin : g_lower
        assign lower = {1'b0, prev[(d-1)*B +: B]} + P1_W;
      end else begin : g_no_lower
        assign lower = same;
      end
      if (d < D - 1) begin : g_higher
        assign higher = {1'b0, prev[(d+1)*B +: B]} + P1_W;
      end else begin : g_no_higher
        assign higher = same;
      end
      wire [WIDE-1:0] m_a = same < jump ? same : jump;
      wire [WIDE-1:0] m_b = lower < higher ? lower : higher;
      wire [WIDE-1:0] m   = m_a < m_b ? m_a : m_b;
      wire [WIDE-1:0] c   = {{(WIDE-COST_BITS){1'b0}}, costs_i[d*COST_BITS +: COST_BITS]};
      wire [WIDE-1:0] sum = c + (m - prev_min_w);  // <= maxCost + P2: the top bit is 0
      assign cells[d*B +: B] = q_in_i ? sum[B-1:0] : c[B-1:0];
      wire unused_top = sum[B];
    end
  endgenerate

  always @(posedge clk_i) begin
    if (rst_i) l_q <= {(B*D){1'b0}};
    else if (load_i) l_q <= cells;
  end

  assign path_o = l_q;

endmodule
