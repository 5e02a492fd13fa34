// stereo_top: the whole SAD pipeline, the Verilog twin of the SystemC model's rtl::StereoTop in SAD mode:
//
//   left/right Avalon-ST -> frame_controller -slot-> line_buffer (left)  -column-> sad_array -costs-> wta_tree
//                                                 \-> line_buffer (right) -column-/                       |
//   disparity Avalon-ST <- disparity_output <-winner------------------------------------------------------/
//                              \-credit_return-> frame_controller
//
// Ports, transfer rules, status codes, latencies and reset behaviour are rtl::StereoTop's (docs/interfaces.md):
// clk, reset (synchronous, active high), left_*/right_* pixel inputs (ready registered, ready latency 0),
// cfg_width/cfg_height (sampled with the left startofpacket beat), disp_* output (disp_invalid marks pixels
// outside the valid region, whose disp_data is 0), status_error (sticky) and status_code (the first error).
//
// Parameters (the structural ones of stereo::PipelineConfig, fixed at elaboration):
//   WINDOW         odd, 3 .. 31             (w, the SAD window)
//   DISPARITIES    1 .. 256                 (D)
//   PARALLEL_UNITS divides DISPARITIES      (P; each pixel takes D / P cycles)
//   MAX_WIDTH      D + w (+ 2 (c / 2)) .. 8192  (line-buffer depth)
//   COST           0 SAD, 1 census          (the matching cost)
//   CENSUS_WINDOW  odd, 3 .. 9              (c, read with COST = 1 only)
//   LR_CHECK       -1 off, or N >= 0        (the left-right check's largest |dR - dL|, stereo::SadConfig::lr_check)
//   MEDIAN         0 off, or 3              (the 3 x 3 median, stereo::SadConfig::median)
//   AGGREGATION    0 box, 1 sgm             (stereo::Aggregation: the window sum alone, or semi-global matching)
//   SGM_PATHS      1 .. 15                  (bit i = path i of stereo::sgm_path::kOrder: L, TL, T, TR; read with SGM)
//   SGM_P1, SGM_P2 0 <= P1 < P2 <= 65535    (the SGM penalties, stereo::SadConfig::sgm_p1 / sgm_p2)
// With census a census_transform per image sits between the controller and its line buffer; the line buffers,
// window registers and SAD units then carry c^2 - 1 bit census vectors, and the units' lanes are Hamming lanes.
// With the left-right check and/or the median (delayed output) lr_check (fed by the cost bus and the winner) and
// median_filter sit between wta_tree and disparity_output, the frame controller runs in its delayed mode, and
// slot_sideband carries the slot's pixel-valid flag and column beside the control word down to them:
//
//   sad_array -costs-> wta_tree -winner-> [lr_check] -> [median_filter] -> disparity_output
//           \-costs------------------------/^
// With SGM (AGGREGATION = 1) sgm_aggregation sits between sad_array and wta_tree, and its bus of path sums is the
// one wta_tree and lr_check read; a slot_sideband carries the slot's SGM fields (centre column, region bits) from
// the controller down to it:
//
//   sad_array -costs-> sgm_aggregation -sums-> wta_tree (and lr_check)
// Derived widths, computed as stereo::PipelineConfig computes them (bitsFor(v) = bits of 0 .. v, at least 1;
// m = maxPixelCost() = 255, or c^2 - 1 with census):
//   ELEMENT_BITS = bufferedPixelBits() (8, or c^2 - 1), LANE_BITS = pixelCostBits() = bitsFor(m),
//   COST_BITS = bitsFor(w^2 m), COLUMN_COST_BITS = bitsFor(w m), DISPARITY_BITS = bitsFor(D - 1),
//   COLUMN_BITS = bitsFor(MAX_WIDTH - 1), WTA_LEVELS = ceil(log2 P), SWEEPS = D / P, GROUP_BITS = bitsFor(D/P - 1),
//   with SGM (n paths) SGM_PATH_BITS = sgmPathBits() = bitsFor(w^2 m + P2), AGGREGATED_COST_BITS =
//   aggregatedCostBits() = bitsFor(n (w^2 m + P2)) (COST_BITS with box), SGM_MIN_WIDTH = sgmMinWidth(),
//   PIPELINE_LATENCY = the sum of the blocks' latencies (stereo_latency.vh): 2 (+ 3 census) + 2 + 3
//   (+ D / P + 3 SGM) + (WTA_LEVELS + 1) (+ 1 check) (+ 4 median) + 1,
//   FIFO_DEPTH = PIPELINE_LATENCY + 4.
// Latency: PIPELINE_LATENCY cycles from the edge that accepts the pixel completing a window to the edge at which
// the sink accepts its disparity (P = D; with P < D add 3 (D / P - 1), rtl::Timing::latencyCycles); the check
// and the median also delay the outputs by D - 1 and W + 1 positions (rtl::Timing::windowLag).
module stereo_top #(
  parameter integer WINDOW         /*verilator public*/ = 9,
  parameter integer DISPARITIES    /*verilator public*/ = 64,
  parameter integer PARALLEL_UNITS /*verilator public*/ = 64,
  parameter integer MAX_WIDTH      /*verilator public*/ = 1024,
  parameter integer COST           /*verilator public*/ = 0,
  parameter integer CENSUS_WINDOW  /*verilator public*/ = 5,
  parameter integer LR_CHECK       /*verilator public*/ = -1,
  parameter integer MEDIAN         /*verilator public*/ = 0,
  parameter integer AGGREGATION    /*verilator public*/ = 0,
  parameter integer SGM_PATHS      /*verilator public*/ = 5,
  parameter integer SGM_P1         /*verilator public*/ = 72,
  parameter integer SGM_P2         /*verilator public*/ = 288
) (
  input  wire        clk,
  input  wire        reset,
  input  wire [7:0]  left_data,
  input  wire        left_valid,
  output wire        left_ready,
  input  wire        left_sop,
  input  wire        left_eop,
  input  wire [7:0]  right_data,
  input  wire        right_valid,
  output wire        right_ready,
  input  wire        right_sop,
  input  wire        right_eop,
  input  wire [15:0] cfg_width,
  input  wire [15:0] cfg_height,
  output wire [15:0] disp_data,
  output wire        disp_invalid,
  output wire        disp_valid,
  input  wire        disp_ready,
  output wire        disp_sop,
  output wire        disp_eop,
  output wire        status_error,
  output wire [7:0]  status_code
);

  function integer bits_for;
    input integer max_value;
    begin
      bits_for = max_value < 2 ? 1 : $clog2(max_value + 1);
    end
  endfunction

  function integer popcount4;
    input integer mask;
    integer i;
    begin
      popcount4 = 0;
      for (i = 0; i < 4; i = i + 1) popcount4 = popcount4 + ((mask >> i) & 1);
    end
  endfunction

`include "stereo_latency.vh"

  localparam integer CENSUS_RADIUS    /*verilator public*/ = COST == 1 ? CENSUS_WINDOW / 2 : 0;
  localparam integer MAX_PIXEL_COST   = COST == 1 ? CENSUS_WINDOW * CENSUS_WINDOW - 1 : 255;
  localparam integer ELEMENT_BITS     /*verilator public*/ = COST == 1 ? CENSUS_WINDOW * CENSUS_WINDOW - 1 : 8;
  localparam integer LANE_BITS        /*verilator public*/ = bits_for(MAX_PIXEL_COST);
  localparam integer COST_BITS        /*verilator public*/ = bits_for(WINDOW * WINDOW * MAX_PIXEL_COST);
  localparam integer COLUMN_COST_BITS /*verilator public*/ = bits_for(WINDOW * MAX_PIXEL_COST);
  localparam integer DISPARITY_BITS   /*verilator public*/ = bits_for(DISPARITIES - 1);
  localparam integer COLUMN_BITS      /*verilator public*/ = bits_for(MAX_WIDTH - 1);
  localparam integer WTA_LEVELS       /*verilator public*/ = PARALLEL_UNITS <= 1 ? 0 : bits_for(PARALLEL_UNITS - 1);
  localparam integer SWEEPS           /*verilator public*/ = DISPARITIES / PARALLEL_UNITS;
  localparam integer GROUP_BITS       /*verilator public*/ = bits_for(SWEEPS - 1);
  localparam integer LR_ON            = LR_CHECK >= 0 ? 1 : 0;
  localparam integer MEDIAN_ON        = MEDIAN == 3 ? 1 : 0;
  localparam integer DELAYED          = LR_ON != 0 || MEDIAN_ON != 0 ? 1 : 0;
  localparam integer SGM_ON           = AGGREGATION == 1 ? 1 : 0;
  localparam integer MAX_COST         = WINDOW * WINDOW * MAX_PIXEL_COST;
  localparam integer SGM_PATH_COUNT   = SGM_ON != 0 ? popcount4(SGM_PATHS) : 0;
  localparam integer SGM_PATH_BITS    /*verilator public*/ = SGM_ON != 0 ? bits_for(MAX_COST + SGM_P2) : 0;
  localparam integer AGGREGATED_COST_BITS /*verilator public*/ =
      SGM_ON != 0 ? bits_for(SGM_PATH_COUNT * (MAX_COST + SGM_P2)) : COST_BITS;
  // Row paths (TL, T, TR): the narrowest frame their memories take, the least W with (W - 1) D / P >= 3.
  localparam integer SGM_MIN_WIDTH    /*verilator public*/ =
      SGM_ON != 0 && (SGM_PATHS & 14) != 0 ? 1 + (3 + SWEEPS - 1) / SWEEPS : 0;
  // The blocks' latencies (stereo_latency.vh, each block's LATENCY), the optional ones where elaborated.
  localparam integer CENSUS_LATENCY   = COST == 1 ? `STEREO_CENSUS_TRANSFORM_LATENCY : 0;
  localparam integer SGM_LATENCY      = SGM_ON != 0 ? `STEREO_SGM_AGGREGATION_LATENCY(SWEEPS) : 0;
  localparam integer WTA_LATENCY      = `STEREO_WTA_TREE_LATENCY(WTA_LEVELS);
  localparam integer TO_WINDOW_COSTS  = `STEREO_FRAME_CONTROLLER_LATENCY + CENSUS_LATENCY +
                                        `STEREO_LINE_BUFFER_LATENCY + `STEREO_SAD_ARRAY_LATENCY;  // slot -> sad_array
  localparam integer TO_COSTS         = TO_WINDOW_COSTS + SGM_LATENCY;  // slot -> the bus wta_tree reads
  localparam integer PIPELINE_LATENCY /*verilator public*/ = TO_COSTS + WTA_LATENCY +
                                                             LR_ON * `STEREO_LR_CHECK_LATENCY +
                                                             MEDIAN_ON * `STEREO_MEDIAN_FILTER_LATENCY +
                                                             `STEREO_DISPARITY_OUTPUT_LATENCY;
  localparam integer FIFO_DEPTH       /*verilator public*/ = PIPELINE_LATENCY + 4;
  localparam integer CTRL_BITS = GROUP_BITS + 7;

  // Parameter constraints (stereo::PipelineConfig::validate): a violation names itself as a missing module.
  generate
    if (WINDOW < 3 || WINDOW > 31 || WINDOW % 2 == 0) begin : g_bad_window
      stereo_top_error_WINDOW_must_be_odd_and_in_3_to_31 u_error ();
    end
    if (DISPARITIES < 1 || DISPARITIES > 256) begin : g_bad_disparities
      stereo_top_error_DISPARITIES_must_be_in_1_to_256 u_error ();
    end
    if (PARALLEL_UNITS < 1 || PARALLEL_UNITS > DISPARITIES || DISPARITIES % PARALLEL_UNITS != 0)
    begin : g_bad_units
      stereo_top_error_PARALLEL_UNITS_must_divide_DISPARITIES u_error ();
    end
    if (MAX_WIDTH < DISPARITIES + WINDOW + 2 * CENSUS_RADIUS || MAX_WIDTH > 8192) begin : g_bad_width
      stereo_top_error_MAX_WIDTH_must_be_in_DISPARITIES_plus_WINDOW_to_8192 u_error ();
    end
    if (COST != 0 && COST != 1) begin : g_bad_cost
      stereo_top_error_COST_must_be_0_sad_or_1_census u_error ();
    end
    if (COST == 1 && (CENSUS_WINDOW < 3 || CENSUS_WINDOW > 9 || CENSUS_WINDOW % 2 == 0)) begin : g_bad_census
      stereo_top_error_CENSUS_WINDOW_must_be_odd_and_in_3_to_9 u_error ();
    end
    if (LR_CHECK < -1) begin : g_bad_lr_check
      stereo_top_error_LR_CHECK_must_be_minus_1_off_or_at_least_0 u_error ();
    end
    if (MEDIAN != 0 && MEDIAN != 3) begin : g_bad_median
      stereo_top_error_MEDIAN_must_be_0_off_or_3 u_error ();
    end
    if (AGGREGATION != 0 && AGGREGATION != 1) begin : g_bad_aggregation
      stereo_top_error_AGGREGATION_must_be_0_box_or_1_sgm u_error ();
    end
    if (SGM_ON != 0 && (SGM_PATHS < 1 || SGM_PATHS > 15)) begin : g_bad_sgm_paths
      stereo_top_error_SGM_PATHS_must_be_a_mask_in_1_to_15 u_error ();
    end
    if (SGM_ON != 0 && (SGM_P1 < 0 || SGM_P2 <= SGM_P1 || SGM_P2 > 65535)) begin : g_bad_sgm_penalties
      stereo_top_error_SGM_P1_and_SGM_P2_must_be_0_le_P1_lt_P2_le_65535 u_error ();
    end
  endgenerate

  wire [CTRL_BITS-1:0]   slot_ctrl;
  wire [7:0]             slot_left, slot_right;
  wire [COLUMN_BITS-1:0] slot_column;
  wire                   slot_pixel_valid;
  wire [COLUMN_BITS-1:0] slot_sgm_centre;
  wire [5:0]             slot_sgm_region;
  wire                   credit_return, output_overflow;

  frame_controller #(
    .WINDOW        (WINDOW),
    .DISPARITIES   (DISPARITIES),
    .PARALLEL_UNITS(PARALLEL_UNITS),
    .MAX_WIDTH     (MAX_WIDTH),
    .FIFO_DEPTH    (FIFO_DEPTH),
    .GROUP_BITS    (GROUP_BITS),
    .COLUMN_BITS   (COLUMN_BITS),
    .CENSUS_RADIUS (CENSUS_RADIUS),
    .DELAYED       (DELAYED),
    .LR_LAG        (LR_ON != 0 ? DISPARITIES - 1 : 0),
    .MEDIAN_ON     (MEDIAN_ON),
    .SGM           (SGM_ON),
    .SGM_MIN_WIDTH (SGM_MIN_WIDTH)
  ) u_controller (
    .clk_i            (clk),
    .rst_i            (reset),
    .left_data_i      (left_data),
    .left_valid_i     (left_valid),
    .left_ready_o     (left_ready),
    .left_sop_i       (left_sop),
    .left_eop_i       (left_eop),
    .right_data_i     (right_data),
    .right_valid_i    (right_valid),
    .right_ready_o    (right_ready),
    .right_sop_i      (right_sop),
    .right_eop_i      (right_eop),
    .cfg_width_i      (cfg_width),
    .cfg_height_i     (cfg_height),
    .ctrl_o           (slot_ctrl),
    .left_px_o        (slot_left),
    .right_px_o       (slot_right),
    .column_o         (slot_column),
    .pixel_valid_o    (slot_pixel_valid),
    .sgm_centre_o     (slot_sgm_centre),
    .sgm_region_o     (slot_sgm_region),
    .credit_return_i  (credit_return),
    .output_overflow_i(output_overflow),
    .status_error_o   (status_error),
    .status_code_o    (status_code)
  );

  // What the line buffers take: the slot and each image's pixel, or (census) each census_transform's slot and
  // vector.
  wire [CTRL_BITS-1:0]    left_lines_ctrl, right_lines_ctrl;
  wire [COLUMN_BITS-1:0]  left_lines_column, right_lines_column;
  wire [ELEMENT_BITS-1:0] left_element, right_element;
  generate
    if (COST == 1) begin : g_census
      census_transform #(
        .CENSUS_WINDOW(CENSUS_WINDOW),
        .MAX_WIDTH    (MAX_WIDTH),
        .COLUMN_BITS  (COLUMN_BITS),
        .GROUP_BITS   (GROUP_BITS)
      ) u_left_census (
        .clk_i   (clk),
        .rst_i   (reset),
        .ctrl_i  (slot_ctrl),
        .px_i    (slot_left),
        .column_i(slot_column),
        .ctrl_o  (left_lines_ctrl),
        .column_o(left_lines_column),
        .vector_o(left_element)
      );
      census_transform #(
        .CENSUS_WINDOW(CENSUS_WINDOW),
        .MAX_WIDTH    (MAX_WIDTH),
        .COLUMN_BITS  (COLUMN_BITS),
        .GROUP_BITS   (GROUP_BITS)
      ) u_right_census (
        .clk_i   (clk),
        .rst_i   (reset),
        .ctrl_i  (slot_ctrl),
        .px_i    (slot_right),
        .column_i(slot_column),
        .ctrl_o  (right_lines_ctrl),
        .column_o(right_lines_column),
        .vector_o(right_element)
      );
    end else begin : g_pixels
      assign left_lines_ctrl    = slot_ctrl;
      assign right_lines_ctrl   = slot_ctrl;
      assign left_lines_column  = slot_column;
      assign right_lines_column = slot_column;
      assign left_element       = slot_left;
      assign right_element      = slot_right;
    end
  endgenerate

  wire [CTRL_BITS-1:0]           left_column_ctrl, right_column_ctrl;
  wire [ELEMENT_BITS*WINDOW-1:0] left_column, right_column;

  line_buffer #(
    .WINDOW      (WINDOW),
    .MAX_WIDTH   (MAX_WIDTH),
    .COLUMN_BITS (COLUMN_BITS),
    .GROUP_BITS  (GROUP_BITS),
    .ELEMENT_BITS(ELEMENT_BITS)
  ) u_left_lines (
    .clk_i   (clk),
    .rst_i   (reset),
    .ctrl_i  (left_lines_ctrl),
    .px_i    (left_element),
    .column_i(left_lines_column),
    .ctrl_o  (left_column_ctrl),
    .column_o(left_column)
  );

  line_buffer #(
    .WINDOW      (WINDOW),
    .MAX_WIDTH   (MAX_WIDTH),
    .COLUMN_BITS (COLUMN_BITS),
    .GROUP_BITS  (GROUP_BITS),
    .ELEMENT_BITS(ELEMENT_BITS)
  ) u_right_lines (
    .clk_i   (clk),
    .rst_i   (reset),
    .ctrl_i  (right_lines_ctrl),
    .px_i    (right_element),
    .column_i(right_lines_column),
    .ctrl_o  (right_column_ctrl),
    .column_o(right_column)
  );
  // Both line buffers carry the same slot; the left one's copy drives the datapath.
  wire unused_right_ctrl = ^right_column_ctrl;

  wire [CTRL_BITS-1:0]                costs_ctrl;
  wire [COST_BITS*PARALLEL_UNITS-1:0] costs;

  sad_array #(
    .WINDOW          (WINDOW),
    .DISPARITIES     (DISPARITIES),
    .PARALLEL_UNITS  (PARALLEL_UNITS),
    .GROUP_BITS      (GROUP_BITS),
    .COST_BITS       (COST_BITS),
    .COLUMN_COST_BITS(COLUMN_COST_BITS),
    .COST            (COST),
    .ELEMENT_BITS    (ELEMENT_BITS),
    .LANE_BITS       (LANE_BITS)
  ) u_sad_array (
    .clk_i         (clk),
    .rst_i         (reset),
    .ctrl_i        (left_column_ctrl),
    .left_column_i (left_column),
    .right_column_i(right_column),
    .ctrl_o        (costs_ctrl),
    .costs_o       (costs)
  );

  // The bus the tree and the check read: the window costs, or with SGM the path sums.
  wire [CTRL_BITS-1:0]                           matched_ctrl;
  wire [AGGREGATED_COST_BITS*PARALLEL_UNITS-1:0] matched_costs;
  generate
    if (SGM_ON != 0) begin : g_sgm
      wire [COLUMN_BITS+5:0] sgm_fields;  // {centre, region} of the slot on sad_array's cost bus
      slot_sideband #(.WIDTH(COLUMN_BITS + 6), .DEPTH(TO_WINDOW_COSTS - `STEREO_FRAME_CONTROLLER_LATENCY)) u_side_sgm (
        .clk_i(clk), .rst_i(reset), .in_i({slot_sgm_centre, slot_sgm_region}), .out_o(sgm_fields));
      sgm_aggregation #(
        .DISPARITIES   (DISPARITIES),
        .PARALLEL_UNITS(PARALLEL_UNITS),
        .SWEEPS        (SWEEPS),
        .GROUP_BITS    (GROUP_BITS),
        .COST_BITS     (COST_BITS),
        .PATH_BITS     (SGM_PATH_BITS),
        .AGG_BITS      (AGGREGATED_COST_BITS),
        .SGM_PATHS     (SGM_PATHS),
        .SGM_P1        (SGM_P1),
        .SGM_P2        (SGM_P2),
        .MAX_WIDTH     (MAX_WIDTH),
        .COLUMN_BITS   (COLUMN_BITS)
      ) u_sgm (
        .clk_i   (clk),
        .rst_i   (reset),
        .ctrl_i  (costs_ctrl),
        .costs_i (costs),
        .centre_i(sgm_fields[COLUMN_BITS+5:6]),
        .region_i(sgm_fields[5:0]),
        .ctrl_o  (matched_ctrl),
        .costs_o (matched_costs)
      );
    end else begin : g_box
      assign matched_ctrl  = costs_ctrl;
      assign matched_costs = costs;
      wire unused_sgm_fields = ^{slot_sgm_centre, slot_sgm_region};
    end
  endgenerate

  wire [CTRL_BITS-1:0]      winner_ctrl;
  wire [DISPARITY_BITS-1:0] winner_disparity;

  wta_tree #(
    .DISPARITIES   (DISPARITIES),
    .PARALLEL_UNITS(PARALLEL_UNITS),
    .GROUP_BITS    (GROUP_BITS),
    .COST_BITS     (AGGREGATED_COST_BITS),
    .DISPARITY_BITS(DISPARITY_BITS)
  ) u_wta (
    .clk_i      (clk),
    .rst_i      (reset),
    .ctrl_i     (matched_ctrl),
    .costs_i    (matched_costs),
    .ctrl_o     (winner_ctrl),
    .disparity_o(winner_disparity)
  );

  // The beat disparity_output takes: the winner, or after the check and/or the median.
  wire [CTRL_BITS-1:0]      out_ctrl;
  wire [DISPARITY_BITS-1:0] out_disparity;
  wire                      out_pixel_valid;
  generate
    if (DELAYED == 0) begin : g_direct
      assign out_ctrl        = winner_ctrl;
      assign out_disparity   = winner_disparity;
      assign out_pixel_valid = 1'b0;
      wire unused_sideband = ^{slot_pixel_valid, slot_column};
    end else begin : g_delayed
      localparam integer SIDE = COLUMN_BITS + 1;                 // {column, pixel_valid}
      wire [SIDE-1:0] side_costs, side_winner;
      slot_sideband #(.WIDTH(SIDE), .DEPTH(TO_COSTS - `STEREO_FRAME_CONTROLLER_LATENCY)) u_side_costs (
        .clk_i(clk), .rst_i(reset), .in_i({slot_column, slot_pixel_valid}), .out_o(side_costs));
      slot_sideband #(.WIDTH(SIDE), .DEPTH(WTA_LATENCY)) u_side_winner (
        .clk_i(clk), .rst_i(reset), .in_i(side_costs), .out_o(side_winner));

      wire [CTRL_BITS-1:0]      checked_ctrl;
      wire [DISPARITY_BITS-1:0] checked_disparity;
      wire                      checked_valid;
      wire [COLUMN_BITS-1:0]    checked_column;
      if (LR_ON != 0) begin : g_lr
        wire [31:0] lr_rejected;  // rejected pixels since reset (the SystemC model's LrCheck::rejected())
        wire unused_lr_rejected = ^lr_rejected;
        lr_check #(
          .DISPARITIES   (DISPARITIES),
          .PARALLEL_UNITS(PARALLEL_UNITS),
          .GROUP_BITS    (GROUP_BITS),
          .COST_BITS     (AGGREGATED_COST_BITS),
          .DISPARITY_BITS(DISPARITY_BITS),
          .MAX_DIFFERENCE(LR_CHECK),
          .WTA_LATENCY   (WTA_LATENCY)
        ) u_lr_check (
          .clk_i          (clk),
          .rst_i          (reset),
          .cost_ctrl_i    (matched_ctrl),
          .cost_valid_i   (side_costs[0]),
          .costs_i        (matched_costs),
          .win_ctrl_i     (winner_ctrl),
          .win_valid_i    (side_winner[0]),
          .win_disparity_i(winner_disparity),
          .ctrl_o         (checked_ctrl),
          .valid_o        (checked_valid),
          .disparity_o    (checked_disparity),
          .rejected_o     (lr_rejected)
        );
        if (MEDIAN_ON != 0) begin : g_column
          wire [COLUMN_BITS-1:0] column_q;
          slot_sideband #(.WIDTH(COLUMN_BITS), .DEPTH(1)) u_side_checked (
            .clk_i(clk), .rst_i(reset), .in_i(side_winner[SIDE-1:1]), .out_o(column_q));
          assign checked_column = column_q;
        end else begin : g_no_column
          assign checked_column = side_winner[SIDE-1:1];
        end
      end else begin : g_no_lr
        assign checked_ctrl      = winner_ctrl;
        assign checked_disparity = winner_disparity;
        assign checked_valid     = side_winner[0];
        assign checked_column    = side_winner[SIDE-1:1];
      end

      if (MEDIAN_ON != 0) begin : g_median
        median_filter #(
          .MAX_WIDTH     (MAX_WIDTH),
          .COLUMN_BITS   (COLUMN_BITS),
          .GROUP_BITS    (GROUP_BITS),
          .SWEEPS        (SWEEPS),
          .DISPARITY_BITS(DISPARITY_BITS)
        ) u_median (
          .clk_i      (clk),
          .rst_i      (reset),
          .ctrl_i     (checked_ctrl),
          .valid_i    (checked_valid),
          .column_i   (checked_column),
          .disparity_i(checked_disparity),
          .ctrl_o     (out_ctrl),
          .valid_o    (out_pixel_valid),
          .disparity_o(out_disparity)
        );
      end else begin : g_no_median
        wire unused_column = ^checked_column;
        assign out_ctrl        = checked_ctrl;
        assign out_disparity   = checked_disparity;
        assign out_pixel_valid = checked_valid;
      end
    end
  endgenerate

  disparity_output #(
    .FIFO_DEPTH    (FIFO_DEPTH),
    .GROUP_BITS    (GROUP_BITS),
    .DISPARITY_BITS(DISPARITY_BITS),
    .PIXEL_VALID_GATES(DELAYED)
  ) u_output (
    .clk_i          (clk),
    .rst_i          (reset),
    .ctrl_i         (out_ctrl),
    .disparity_i    (out_disparity),
    .pixel_valid_i  (out_pixel_valid),
    .disp_data_o    (disp_data),
    .disp_invalid_o (disp_invalid),
    .disp_valid_o   (disp_valid),
    .disp_ready_i   (disp_ready),
    .disp_sop_o     (disp_sop),
    .disp_eop_o     (disp_eop),
    .credit_return_o(credit_return),
    .overflow_o     (output_overflow)
  );

endmodule
