// frame_controller: the pipeline's FSM. It takes pixel pairs from the two Avalon-ST inputs, counts rows and
// columns, works out each output pixel's validity and framing, and issues one slot per cycle to the datapath:
// a (pixel, disparity group) to process and, independently, at most one output pixel to emit.
//
// - Inputs: each stream lands in a 2-entry FIFO with a registered ready; a pair is taken when both hold a beat.
//   cfg_width/cfg_height are stored with each left beat and apply from the frame's startofpacket pair.
// - Sweeps: each pixel takes D / P slots (groups 0 .. D/P - 1); the input is back-pressured meanwhile.
// - Output order: pixel k of a W x H frame completes output pixel k - (rW + r) (r = w / 2). After a frame's last
//   pixel the controller flushes rW + r border pixels (all invalid) on slots that emit nothing, or of their own.
// - Validity: the completing input pixel has y >= 2r and x >= D - 1 + 2r. The output is due (emit) when
//   y > r or (y = r and x >= r), and it starts the output packet at y = r, x = r (no multiplier: x < W).
// - Credits: at most FIFO_DEPTH output pixels are in flight between here and the sink.
// - Protocol checks (status_error sticky, status_code the first error): 1 a pixel outside a frame (dropped),
//   2 startofpacket inside a frame, 3 endofpacket missing at pixel W x H or present elsewhere, 4 frame size not
//   in [D + w, MAX_WIDTH] x [w, 8192] (the pair is dropped), 5 output FIFO overflow. Codes as rtl::ProtocolError
//   (6, a prefilter's error, exists only in the OpenCV mode).
//
// Parameters: WINDOW, DISPARITIES, PARALLEL_UNITS, MAX_WIDTH, FIFO_DEPTH (the output FIFO's credits), the
// derived GROUP_BITS, COLUMN_BITS (stereo_top computes them), and CENSUS_RADIUS (c / 2 with census cost, else 0):
// with census every r above is the margin R = r + c / 2 (the census transforms delay the image by c / 2 rows and
// columns), and the frame size limits are [D + w + 2 (c / 2), MAX_WIDTH] x [w + 2 (c / 2), 8192].
// Delayed output (DELAYED = 1: the left-right check and/or the median after the tree): the outputs lag by
// E = LR_LAG (D - 1 with the check) + MEDIAN_ON (W + 1) more pixels, so output pixel k - (R W + R + E) leaves
// with input pixel k (R W + R + E = (R + MEDIAN_ON) W + R + LR_LAG + MEDIAN_ON with the last term below W: the
// tags stay constant comparisons of x and y), its validity from its own position (output column and row
// counters); each work slot carries in
// pixel_valid_o the validity of the pixel its window completes (the non-delayed rule above); a frame's
// R W + R + E last outputs are flushed on slots of their own (no pair is taken meanwhile: the next frame waits),
// each marked "from work" with the column the position would have had (its own counter), so that lr_check and
// median_filter see every stream position. rtl::FrameController's delayed mode, cycle for cycle.
// SGM (SGM = 1): each work slot also carries its window's centre column xc (x - R, or x - R + W in a row's first R
// slots, which centre on the row before) and the region bits (sgm_region_o: bit i when q = p - r of path i lies in
// the valid region V, with p itself in V; bit 4 p in V; bit 5 xc = W - 1), and an emitting pixel takes its credit
// at its first group, so that its D / P slots follow back to back (sgm_aggregation re-serialises a pixel's sums at
// a fixed latency); frames narrower than SGM_MIN_WIDTH (stereo::PipelineConfig::sgmMinWidth()) are refused (4).
// rtl::FrameController's SGM fields, cycle for cycle.
// Latency: 2 cycles (input FIFO register, slot register), as rtl::FrameController::kLatency.
// Reset (synchronous, rst_i high): FIFOs empty, ready low, idle, no slot, status cleared.
// Assertions (STEREO_ASSERTIONS, hdl/stereo_assert.vh; the input FIFOs' push and pop: sync_fifo's): at most
// FIFO_DEPTH output pixels in flight (no emit without a credit, no credit returned with none out);
// status_code one of the codes above; the row, column and group counters inside the frame.
`include "stereo_assert.vh"
module frame_controller #(
  parameter integer WINDOW         = 9,
  parameter integer DISPARITIES    = 64,
  parameter integer PARALLEL_UNITS = 64,
  parameter integer MAX_WIDTH      = 1024,
  parameter integer FIFO_DEPTH     = 19,
  parameter integer GROUP_BITS     = 1,
  parameter integer COLUMN_BITS    = 10,
  parameter integer CENSUS_RADIUS  = 0,
  parameter integer DELAYED        = 0,
  parameter integer LR_LAG         = 0,
  parameter integer MEDIAN_ON      = 0,
  parameter integer SGM            = 0,
  parameter integer SGM_MIN_WIDTH  = 0
) (
  input  wire                   clk_i,
  input  wire                   rst_i,
  input  wire [7:0]             left_data_i,
  input  wire                   left_valid_i,
  output wire                   left_ready_o,
  input  wire                   left_sop_i,
  input  wire                   left_eop_i,
  input  wire [7:0]             right_data_i,
  input  wire                   right_valid_i,
  output wire                   right_ready_o,
  input  wire                   right_sop_i,
  input  wire                   right_eop_i,
  input  wire [15:0]            cfg_width_i,
  input  wire [15:0]            cfg_height_i,
  // The slot: control word, the pair's pixels and the column (line-buffer address).
  output wire [GROUP_BITS+6:0]  ctrl_o,
  output wire [7:0]             left_px_o,
  output wire [7:0]             right_px_o,
  output wire [COLUMN_BITS-1:0] column_o,
  output wire                   pixel_valid_o,
  output wire [COLUMN_BITS-1:0] sgm_centre_o,
  output wire [5:0]             sgm_region_o,
  input  wire                   credit_return_i,
  input  wire                   output_overflow_i,
  output wire                   status_error_o,
  output wire [7:0]             status_code_o
);

`include "stereo_ctrl.vh"
`include "stereo_latency.vh"

  // The block's latency (stereo_latency.vh): its registers give it, the latency tests and stereo_top read it.
  /* verilator lint_off UNUSEDPARAM */
  localparam integer LATENCY /*verilator public*/ = `STEREO_FRAME_CONTROLLER_LATENCY;
  /* verilator lint_on UNUSEDPARAM */

  localparam integer R          = WINDOW / 2 + CENSUS_RADIUS;  // the margin
  localparam integer SWEEPS     = DISPARITIES / PARALLEL_UNITS;
  localparam integer MAX_HEIGHT = 8192;  // stereo::Limits::kMaxHeight
  // Frame width register (0 .. MAX_WIDTH), row counter (0 .. MAX_HEIGHT - 1), the flush counter (up to rW + r)
  // and the credit counter (0 .. FIFO_DEPTH), each bitsFor() of its largest value.
  localparam integer WIDTH_BITS  = $clog2(MAX_WIDTH + 1);
  localparam integer ROW_BITS    = $clog2(MAX_HEIGHT);  // bitsFor(MAX_HEIGHT - 1)
  localparam integer LAG_BITS    = $clog2(R * (MAX_WIDTH + 1) + 1);
  localparam integer CREDIT_BITS = $clog2(FIFO_DEPTH + 1);
  localparam integer NEXT_BITS   = $clog2(SWEEPS + 1);  // the group counter runs 0 .. D / P
  // Delayed output: the lag R W + R + E, at most R (MAX_WIDTH + 1) + LR_LAG + MEDIAN_ON (MAX_WIDTH + 1).
  localparam integer DLAG_BITS   = $clog2(R * (MAX_WIDTH + 1) + LR_LAG + MEDIAN_ON * (MAX_WIDTH + 1) + 1);
  localparam integer FLUSH_BITS  = DELAYED != 0 ? DLAG_BITS : LAG_BITS;

  localparam integer MIN_W_BOX = DISPARITIES + WINDOW + 2 * CENSUS_RADIUS;
  localparam integer MIN_W = SGM_MIN_WIDTH > MIN_W_BOX ? SGM_MIN_WIDTH : MIN_W_BOX;
  localparam integer MIN_H = WINDOW + 2 * CENSUS_RADIUS;
  localparam integer FIRST_X = DISPARITIES - 1 + 2 * R;
  localparam integer LAST_GROUP = SWEEPS - 1;
  localparam integer TWO_R = 2 * R;
  localparam [15:0]            MIN_WIDTH   = MIN_W[15:0];
  localparam [15:0]            MAX_WIDTH16 = MAX_WIDTH[15:0];
  localparam [15:0]            MIN_HEIGHT  = MIN_H[15:0];
  localparam [15:0]            MAX_HEIGHT16 = MAX_HEIGHT[15:0];
  localparam [COLUMN_BITS-1:0] X_R         = R[COLUMN_BITS-1:0];
  localparam [COLUMN_BITS-1:0] X_VALID     = FIRST_X[COLUMN_BITS-1:0];
  localparam [ROW_BITS-1:0]    Y_R         = R[ROW_BITS-1:0];
  localparam [ROW_BITS-1:0]    Y_VALID     = TWO_R[ROW_BITS-1:0];
  localparam [NEXT_BITS-1:0]   G_LAST      = LAST_GROUP[NEXT_BITS-1:0];
  localparam [LAG_BITS-1:0]    LAG_R       = R[LAG_BITS-1:0];
  localparam [CREDIT_BITS-1:0] CREDITS     = FIFO_DEPTH[CREDIT_BITS-1:0];

  localparam [2:0] E_NONE = 3'd0, E_MISSING_SOP = 3'd1, E_UNEXPECTED_SOP = 3'd2, E_EOP_MISMATCH = 3'd3,
                   E_FRAME_SIZE = 3'd4, E_OVERFLOW = 3'd5;

  // ---------------------------------------------------------------------------------------------------------------
  // Registers.
  // Input FIFOs (sync_fifo, depth 2, below) and their registered ready.
  reg        l_ready_q, r_ready_q;
  // Frame being received.
  reg                   run_q;  // 0 idle (waiting for startofpacket), 1 inside a frame
  reg [WIDTH_BITS-1:0]  width_q;
  reg [ROW_BITS:0]      height_q;
  reg [COLUMN_BITS-1:0] x_q;
  reg [ROW_BITS-1:0]    y_q;
  // Pixel being swept.
  reg                   active_q;
  reg [NEXT_BITS-1:0]   group_q;
  reg [7:0]             px_l_q, px_r_q;
  reg [COLUMN_BITS-1:0] px_x_q;
  reg                   tag_emit_q, tag_invalid_q, tag_sop_q, ends_frame_q, pv_q;
  // Output bookkeeping and status.
  reg [FLUSH_BITS-1:0]  flush_q;
  reg [CREDIT_BITS-1:0] in_flight_q;
  reg                   error_q;
  reg [2:0]             code_q;
  // Slot register.
  reg [CTRL_BITS-1:0]   slot_ctrl_q;
  reg [7:0]             slot_l_q, slot_r_q;
  reg [COLUMN_BITS-1:0] slot_x_q;
  reg                   slot_pv_q;
  wire [COLUMN_BITS-1:0] slot_centre;  // SGM's fields (g_sgm's registers; 0 without SGM)
  wire [5:0]             slot_region;

  // ---------------------------------------------------------------------------------------------------------------
  // The input FIFOs: left entries {pixel, sop, eop, width, height}, right entries {pixel, sop, eop}; the pair at
  // their heads.
  localparam integer L_HEIGHT = 0, L_WIDTH = 16, L_EOP = 32, L_SOP = 33, L_PIXEL = 34, L_ENTRY_BITS = 42;
  localparam integer R_EOP = 0, R_SOP = 1, R_PIXEL = 2, R_ENTRY_BITS = 10;
  wire                    take;  // both heads popped (assigned below, per mode)
  wire                    l_push = left_valid_i && l_ready_q;
  wire                    r_push = right_valid_i && r_ready_q;
  wire [L_ENTRY_BITS-1:0] l_head, unused_l_next_head;
  wire [R_ENTRY_BITS-1:0] r_head, unused_r_next_head;
  wire [1:0]              l_count, r_count, l_count_d, r_count_d;
  sync_fifo #(.WIDTH(L_ENTRY_BITS), .DEPTH(2)) u_left_fifo (
    .clk_i       (clk_i),
    .rst_i       (rst_i),
    .push_i      (l_push),
    .data_i      ({left_data_i, left_sop_i, left_eop_i, cfg_width_i, cfg_height_i}),
    .pop_i       (take),
    .head_o      (l_head),
    .count_o     (l_count),
    .count_next_o(l_count_d),
    .next_head_o (unused_l_next_head)
  );
  sync_fifo #(.WIDTH(R_ENTRY_BITS), .DEPTH(2)) u_right_fifo (
    .clk_i       (clk_i),
    .rst_i       (rst_i),
    .push_i      (r_push),
    .data_i      ({right_data_i, right_sop_i, right_eop_i}),
    .pop_i       (take),
    .head_o      (r_head),
    .count_o     (r_count),
    .count_next_o(r_count_d),
    .next_head_o (unused_r_next_head)
  );
  wire [7:0]  l_px = l_head[L_PIXEL +: 8];
  wire        l_sop = l_head[L_SOP];
  wire        l_eop = l_head[L_EOP];
  wire [15:0] l_width = l_head[L_WIDTH +: 16];
  wire [15:0] l_height = l_head[L_HEIGHT +: 16];
  wire [7:0]  r_px = r_head[R_PIXEL +: 8];
  wire        r_sop = r_head[R_SOP];
  wire        r_eop = r_head[R_EOP];

  wire flushing = flush_q != {FLUSH_BITS{1'b0}};
  // A pair is taken (popped) when no pixel is being swept and both FIFOs hold a beat (with delayed output, and
  // no flush running).
  wire size_ok = l_width >= MIN_WIDTH && l_width <= MAX_WIDTH16 && l_height >= MIN_HEIGHT &&
                 l_height <= MAX_HEIGHT16;
  wire err_missing_sop = take && !run_q && !(l_sop && r_sop);
  wire err_frame_size  = take && !run_q && l_sop && r_sop && !size_ok;
  wire admit = take && !err_missing_sop && !err_frame_size;
  // The admitted pixel's frame size and position (a frame's first pair starts at 0, 0 with its own size).
  wire [WIDTH_BITS-1:0]  frame_w = run_q ? width_q : l_width[WIDTH_BITS-1:0];
  wire [ROW_BITS:0]      frame_h = run_q ? height_q : l_height[ROW_BITS:0];
  wire [COLUMN_BITS-1:0] adm_x = run_q ? x_q : {COLUMN_BITS{1'b0}};
  wire [ROW_BITS-1:0]    adm_y = run_q ? y_q : {ROW_BITS{1'b0}};
  wire [WIDTH_BITS-1:0]  adm_x_wide = {{(WIDTH_BITS-COLUMN_BITS){1'b0}}, adm_x};
  wire [ROW_BITS:0]      adm_y_wide = {1'b0, adm_y};
  wire row_last = adm_x_wide == frame_w - 1'b1;
  wire last = row_last && adm_y_wide == frame_h - 1'b1;
  wire err_unexpected_sop = admit && run_q && (l_sop || r_sop);
  wire err_eop_mismatch   = admit && (l_eop != last || r_eop != last);
  // The output the admitted pixel completes (with delayed output: the output that leaves with it).
  wire adm_emit, adm_sop, adm_invalid;
  wire adm_pixel_valid = adm_y >= Y_VALID && adm_x >= X_VALID;  // its window lies in the valid region
  wire flag_invalid, flag_from_work;  // the slot's out_invalid and emit_from_work flags
  wire [COLUMN_BITS-1:0] slot_x_d;    // the slot's column
  wire [FLUSH_BITS-1:0]  flush_load;  // the frame's flush count (loaded after its last pixel)
  wire pixel_valid_d;

  // The (pixel, group) to process this slot: the swept pixel's next group, or the pair just admitted.
  wire                   have_work   = active_q || admit;
  wire [NEXT_BITS-1:0]   cur_group   = active_q ? group_q : {NEXT_BITS{1'b0}};
  wire                   cur_emit    = active_q ? tag_emit_q : adm_emit;
  wire                   cur_invalid = active_q ? tag_invalid_q : adm_invalid;
  wire                   cur_sop     = active_q ? tag_sop_q : adm_sop;
  wire                   cur_ends    = active_q ? ends_frame_q : last;
  wire                   cur_pixel_valid = active_q ? pv_q : adm_pixel_valid;
  wire [7:0]             cur_l       = active_q ? px_l_q : l_px;
  wire [7:0]             cur_r       = active_q ? px_r_q : r_px;
  wire [COLUMN_BITS-1:0] cur_x       = active_q ? px_x_q : adm_x;
  wire                   last_group  = have_work && cur_group == G_LAST;
  wire                   work_emits  = last_group && cur_emit;

  wire [CREDIT_BITS-1:0] in_flight_ret = in_flight_q - {{(CREDIT_BITS-1){1'b0}}, credit_return_i};
  wire                   credit = in_flight_ret < CREDITS;
  // Where the credit is taken: at an emitting pixel's last group, or with SGM at its first, so that its groups then
  // follow on consecutive slots (once the first is out, nothing else takes the credit or starts a flush before the
  // last one).
  wire gate = SGM != 0 ? have_work && cur_group == {NEXT_BITS{1'b0}} && cur_emit : work_emits;
  // Border pixels of the previous frame go first; they ride on slots that emit nothing.
  wire issue      = flushing ? have_work && !gate : have_work && (!gate || credit);
  wire flush_emit = flushing && credit;
  wire emit       = flush_emit || (issue && work_emits);
  wire pixel_done = issue && cur_group == G_LAST;
  // rW + r border pixels follow a frame's last pixel (r W: a constant multiplier, shifts and adds).
  wire [LAG_BITS-1:0] width_lag = {{(LAG_BITS-WIDTH_BITS){1'b0}}, width_q};
  wire [LAG_BITS-1:0] frame_lag = width_lag * LAG_R + LAG_R;
  wire frame_start = admit && !run_q;

  generate
    if (DELAYED == 0) begin : g_direct
      assign adm_emit        = adm_y > Y_R || (adm_y == Y_R && adm_x >= X_R);
      assign adm_sop         = adm_y == Y_R && adm_x == X_R;
      assign adm_invalid     = !adm_pixel_valid;
      assign take            = !active_q && l_count != 2'd0 && r_count != 2'd0;
      assign flag_invalid    = emit && (flushing || cur_invalid);
      assign flag_from_work  = issue && work_emits;
      assign slot_x_d        = issue ? cur_x : {COLUMN_BITS{1'b0}};
      assign flush_load      = frame_lag;
      assign pixel_valid_d   = 1'b0;
      wire unused_delayed = ^{frame_start, cur_pixel_valid};
    end else begin : g_delayed
      localparam integer FIRST_XO = DISPARITIES - 1 + R;
      // The lag R W + R + E = RA W + XA with XA < W (a frame is at least D + 2 R + 1 wide): the first output is due
      // at row RA, column XA, so the tags are constant comparisons as without the delay.
      localparam integer RA = R + MEDIAN_ON;
      localparam integer XA = R + LR_LAG + MEDIAN_ON;
      localparam [ROW_BITS-1:0]    Y_A = RA[ROW_BITS-1:0];
      localparam [COLUMN_BITS-1:0] X_A = XA[COLUMN_BITS-1:0];
      localparam integer EXTRA_CONST = LR_LAG + MEDIAN_ON;  // D - 1, + 1 of the median's W + 1
      localparam [DLAG_BITS-1:0] LAG_E   = EXTRA_CONST[DLAG_BITS-1:0];
      localparam [16:0] R17 = R[16:0];
      localparam [16:0] FIRST_XO17 = FIRST_XO[16:0];
      reg [COLUMN_BITS-1:0] xo_q, fcol_q;
      reg [ROW_BITS:0]      yo_q;
      // The flush count R W + R + E: the undelayed lag plus E (one adder, and one more for the median's W).
      wire [DLAG_BITS-1:0] w_lag = {{(DLAG_BITS-WIDTH_BITS){1'b0}}, width_q};
      wire [DLAG_BITS-1:0] base_lag = {{(DLAG_BITS-LAG_BITS){1'b0}}, frame_lag};
      wire [DLAG_BITS-1:0] lag = base_lag + LAG_E + (MEDIAN_ON != 0 ? w_lag : {DLAG_BITS{1'b0}});
      // The next output's own position against the valid region: rows [R, H - R), columns [D - 1 + R, W - R).
      wire [16:0] xo17 = {{(17-COLUMN_BITS){1'b0}}, xo_q};
      wire [16:0] yo17 = {{(16-ROW_BITS){1'b0}}, yo_q};
      wire [16:0] w17  = {{(17-WIDTH_BITS){1'b0}}, width_q};
      wire [16:0] h17  = {{(16-ROW_BITS){1'b0}}, height_q};
      wire out_valid = yo17 >= R17 && yo17 + R17 < h17 && xo17 >= FIRST_XO17 && xo17 + R17 < w17;
      wire [COLUMN_BITS-1:0] xo_next = xo17 + 17'd1 == w17 ? {COLUMN_BITS{1'b0}} : xo_q + 1'b1;
      wire [COLUMN_BITS-1:0] fcol_next = {{(17-COLUMN_BITS){1'b0}}, fcol_q} + 17'd1 == w17 ? {COLUMN_BITS{1'b0}}
                                                                                          : fcol_q + 1'b1;
      assign adm_emit        = adm_y > Y_A || (adm_y == Y_A && adm_x >= X_A);
      assign adm_sop         = adm_y == Y_A && adm_x == X_A;
      assign adm_invalid     = !out_valid;
      assign take            = !active_q && l_count != 2'd0 && r_count != 2'd0 && !flushing;
      assign flag_invalid    = emit && (flushing ? !out_valid : cur_invalid);
      assign flag_from_work  = (issue && work_emits) || flush_emit;
      assign slot_x_d        = issue ? cur_x : flush_emit ? fcol_q : {COLUMN_BITS{1'b0}};
      assign flush_load      = lag;
      assign pixel_valid_d   = issue && cur_pixel_valid;
      always @(posedge clk_i) begin
        if (rst_i) begin
          xo_q    <= {COLUMN_BITS{1'b0}};
          yo_q    <= {(ROW_BITS+1){1'b0}};
          fcol_q  <= {COLUMN_BITS{1'b0}};
        end else begin
          if (frame_start) begin
            xo_q    <= {COLUMN_BITS{1'b0}};
            yo_q    <= {(ROW_BITS+1){1'b0}};
          end else begin
            if (emit) begin
              xo_q <= xo_next;
              if (xo_next == {COLUMN_BITS{1'b0}}) yo_q <= yo_q + 1'b1;
            end
          end
          if (pixel_done && cur_ends) fcol_q <= {COLUMN_BITS{1'b0}};
          else if (flush_emit) fcol_q <= fcol_next;
        end
      end
    end
  endgenerate

  // SGM's slot fields of the (pixel, group) issued: computed with the pair, kept for its later groups.
  generate
    if (SGM != 0) begin : g_sgm
      localparam [WIDTH_BITS-1:0] R_W = R[WIDTH_BITS-1:0];
      reg [COLUMN_BITS-1:0] centre_q, slot_centre_q;
      reg [5:0]             region_q, slot_region_q;
      // The window's centre column, modulo W (a row's first R pairs centre on the row before).
      wire [WIDTH_BITS-1:0] centre_w = adm_x >= X_R ? adm_x_wide - R_W : adm_x_wide + frame_w - R_W;
      // q = p - r in V: the left neighbour needs x - 1 >= D - 1 + 2R, the row above y - 1 >= 2R, the right one
      // x + 1 < W; all with p in V (rows below V and columns right of it are never reached).
      wire left_in  = adm_x > X_VALID;
      wire above_in = adm_y > Y_VALID;
      wire [5:0] adm_region = {centre_w == frame_w - 1'b1, adm_pixel_valid,
                               adm_pixel_valid && above_in && !row_last, adm_pixel_valid && above_in,
                               adm_pixel_valid && above_in && left_in, adm_pixel_valid && left_in};
      always @(posedge clk_i) begin
        if (admit) begin
          centre_q <= centre_w[COLUMN_BITS-1:0];
          region_q <= adm_region;
        end
      end
      wire [COLUMN_BITS-1:0] cur_centre = active_q ? centre_q : centre_w[COLUMN_BITS-1:0];
      wire [5:0]             cur_region = active_q ? region_q : adm_region;
      always @(posedge clk_i) begin
        if (rst_i) begin
          slot_centre_q <= {COLUMN_BITS{1'b0}};
          slot_region_q <= 6'd0;
        end else begin
          slot_centre_q <= issue ? cur_centre : {COLUMN_BITS{1'b0}};
          slot_region_q <= issue ? cur_region : 6'd0;
        end
      end
      assign slot_centre = slot_centre_q;
      assign slot_region = slot_region_q;
      if (WIDTH_BITS > COLUMN_BITS) begin : g_unused_top
        wire unused_centre_top = ^centre_w[WIDTH_BITS-1:COLUMN_BITS];
      end
    end else begin : g_no_sgm
      assign slot_centre = {COLUMN_BITS{1'b0}};
      assign slot_region = 6'd0;
    end
  endgenerate

  // First error of this edge, in the SystemC model's order.
  reg [2:0] new_code;
  always @* begin
    if (output_overflow_i)       new_code = E_OVERFLOW;
    else if (err_missing_sop)    new_code = E_MISSING_SOP;
    else if (err_frame_size)     new_code = E_FRAME_SIZE;
    else if (err_unexpected_sop) new_code = E_UNEXPECTED_SOP;
    else if (err_eop_mismatch)   new_code = E_EOP_MISMATCH;
    else                         new_code = E_NONE;
  end

  // The slot's control word.
  wire [GROUP_BITS-1:0] slot_group = issue ? cur_group[GROUP_BITS-1:0] : {GROUP_BITS{1'b0}};
  // Each flag at its field of stereo_ctrl.vh.
  reg  [CTRL_BITS-1:0]  slot_ctrl_d;
  always @* begin
    slot_ctrl_d                           = {CTRL_BITS{1'b0}};
    slot_ctrl_d[CTRL_WORK]                = issue;
    slot_ctrl_d[CTRL_NEW_COLUMN]          = issue && cur_group == {NEXT_BITS{1'b0}};
    slot_ctrl_d[CTRL_EMIT]                = emit;
    slot_ctrl_d[CTRL_EMIT_FROM_WORK]      = flag_from_work;
    slot_ctrl_d[CTRL_OUT_INVALID]         = flag_invalid;
    slot_ctrl_d[CTRL_OUT_SOP]             = emit && !flushing && cur_sop;
    slot_ctrl_d[CTRL_OUT_EOP]             = flushing && flush_emit && flush_q == {{(FLUSH_BITS-1){1'b0}}, 1'b1};
    slot_ctrl_d[CTRL_GROUP +: GROUP_BITS] = slot_group;
  end

  // ---------------------------------------------------------------------------------------------------------------
  always @(posedge clk_i) begin
    if (rst_i) begin
      l_ready_q <= 1'b0; r_ready_q <= 1'b0;
      run_q <= 1'b0;
      width_q <= {WIDTH_BITS{1'b0}};
      height_q <= {(ROW_BITS+1){1'b0}};
      x_q <= {COLUMN_BITS{1'b0}};
      y_q <= {ROW_BITS{1'b0}};
      active_q <= 1'b0;
      group_q <= {NEXT_BITS{1'b0}};
      ends_frame_q <= 1'b0;
      flush_q <= {FLUSH_BITS{1'b0}};
      in_flight_q <= {CREDIT_BITS{1'b0}};
      error_q <= 1'b0;
      code_q <= E_NONE;
      slot_ctrl_q <= {CTRL_BITS{1'b0}};
      slot_l_q <= 8'd0;
      slot_r_q <= 8'd0;
      slot_x_q <= {COLUMN_BITS{1'b0}};
      slot_pv_q <= 1'b0;
    end else begin
      // Input FIFOs: ready while a beat fits after this edge.
      l_ready_q <= l_count_d != 2'd2;
      r_ready_q <= r_count_d != 2'd2;
      // Frame position.
      if (admit) begin
        run_q <= !last;
        width_q <= frame_w;
        height_q <= frame_h;
        if (row_last) begin
          x_q <= {COLUMN_BITS{1'b0}};
          y_q <= adm_y + 1'b1;
        end else begin
          x_q <= adm_x + 1'b1;
          y_q <= adm_y;
        end
      end
      // Swept pixel.
      if (admit) begin
        ends_frame_q <= last;
        active_q <= 1'b1;
        group_q <= {NEXT_BITS{1'b0}};
      end
      if (issue) begin
        group_q <= cur_group + 1'b1;
        if (pixel_done) active_q <= 1'b0;
      end
      // Flush and credits.
      if (pixel_done && cur_ends) flush_q <= flush_load;
      else if (flush_emit) flush_q <= flush_q - 1'b1;
      in_flight_q <= in_flight_ret + {{(CREDIT_BITS-1){1'b0}}, emit};
      // Status.
      if (!error_q && new_code != E_NONE) begin
        error_q <= 1'b1;
        code_q <= new_code;
      end
      // Slot.
      slot_ctrl_q <= slot_ctrl_d;
      slot_l_q <= issue ? cur_l : 8'd0;
      slot_r_q <= issue ? cur_r : 8'd0;
      slot_x_q <= slot_x_d;
      slot_pv_q <= pixel_valid_d;
    end
  end

  // Pixel registers of the swept pixel: data, no reset.
  always @(posedge clk_i) begin
    if (admit) begin
      px_l_q <= l_px;
      px_r_q <= r_px;
      px_x_q <= adm_x;
      tag_emit_q <= adm_emit;
      tag_invalid_q <= adm_invalid;
      tag_sop_q <= adm_sop;
      pv_q <= adm_pixel_valid;
    end
  end

  assign left_ready_o   = l_ready_q;
  assign right_ready_o  = r_ready_q;
  assign ctrl_o         = slot_ctrl_q;
  assign left_px_o      = slot_l_q;
  assign right_px_o     = slot_r_q;
  assign column_o       = slot_x_q;
  assign pixel_valid_o  = slot_pv_q;
  assign sgm_centre_o   = slot_centre;
  assign sgm_region_o   = slot_region;
  assign status_error_o = error_q;
  assign status_code_o  = {5'd0, code_q};

`ifdef STEREO_ASSERTIONS
  wire [31:0] x_w = {{(32-COLUMN_BITS){1'b0}}, x_q};
  wire [31:0] y_w = {{(32-ROW_BITS){1'b0}}, y_q};
  wire [31:0] w_w = {{(32-WIDTH_BITS){1'b0}}, width_q};
  wire [31:0] h_w = {{(31-ROW_BITS){1'b0}}, height_q};
  always @(posedge clk_i) begin
    if (!rst_i) begin
      /* verilator lint_off CMPCONST */  // constant when the depth is 2^n - 1
      `STEREO_ASSERT(in_flight_q <= CREDITS, "credits: more output pixels in flight than FIFO_DEPTH")
      /* verilator lint_on CMPCONST */
      `STEREO_ASSERT(!(emit && in_flight_ret == CREDITS), "credits: an output pixel emitted without a credit")
      `STEREO_ASSUME(!(credit_return_i && in_flight_q == {CREDIT_BITS{1'b0}}), "credits: a credit returned with no output pixel in flight")
      `STEREO_ASSERT(code_q <= E_OVERFLOW, "status_code is not one of the documented codes 0 .. 5 (docs/interfaces.md)")
      `STEREO_ASSERT(error_q == (code_q != E_NONE), "status_error is not 'status_code != 0'")
      `STEREO_ASSERT(!run_q || (x_w < w_w && y_w < h_w), "counters: the next pixel's column or row outside the frame")
      `STEREO_ASSERT(!active_q || group_q <= G_LAST, "counters: the disparity group beyond D / P - 1")
    end
  end
`endif

`ifdef FORMAL
  // Proof harness (tools/formal.sh, small parameters, DELAYED = 0): reset in the first cycle, the inputs free but
  // for the output stage's credit rule (above, an assumption here). Proved: every assertion above; reachable: the
  // credits used up, a full input FIFO, a frame's last pixel and its flush, a protocol error.
  reg f_past = 1'b0;
  always @(posedge clk_i) f_past <= 1'b1;
  always @* if (!f_past) assume (rst_i);
  always @(posedge clk_i) begin
    if (!rst_i) begin
      // The registered ready is low while its FIFO is full (so no push into it: the invariant that makes it inductive).
      assert (!(l_ready_q && l_count == 2'd2) && !(r_ready_q && r_count == 2'd2));
    end
    if (f_past && !rst_i) begin
      cover (in_flight_q == CREDITS);
      cover (l_count == 2'd2 && r_count == 2'd2);
      cover (admit && last);
      cover (flush_emit);
      cover (error_q);
    end
  end
`endif

endmodule
