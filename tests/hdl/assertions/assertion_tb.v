// A small Verilog-2005 harness for the RTL's assertions (hdl/stereo_assert.vh): it drives stereo_top with FRAMES
// frames of WIDTH x HEIGHT pixels (pseudo-random pixels, the right image the left one shifted by 3 columns), with
// input gaps (each input on its own, probability GAP / 256) and output stalls (STALL / 256), and ends with
// "harness: done" once FRAMES output packets have ended; exit status 0. A failed assertion ends the run first
// ("stereo assertion failed in <instance>: <rule>", $fatal: exit status 1); so does a run that stops producing
// output (a watchdog). Parameters of the DUT are the harness's (-P assertion_tb.NAME=VALUE).
`timescale 1ns / 1ps
module assertion_tb;
  parameter integer WINDOW = 5;
  parameter integer DISPARITIES = 16;
  parameter integer PARALLEL_UNITS = 4;
  parameter integer MAX_WIDTH = 64;
  parameter integer COST = 0;
  parameter integer CENSUS_WINDOW = 5;
  parameter integer LR_CHECK = -1;
  parameter integer MEDIAN = 0;
  parameter integer AGGREGATION = 0;
  parameter integer SGM_PATHS = 5;
  parameter integer WIDTH = 32;
  parameter integer HEIGHT = 10;
  parameter integer FRAMES = 2;
  parameter integer GAP = 64;
  parameter integer STALL = 96;
  parameter integer WATCHDOG = 20000;

  reg clk = 1'b0;
  reg reset = 1'b1;
  always #5 clk = !clk;

  // One 32-bit LFSR-like generator per random stream (xorshift).
  function [31:0] next_rand;
    input [31:0] s;
    reg [31:0] t;
    begin
      t = s ^ (s << 13);
      t = t ^ (t >> 17);
      next_rand = t ^ (t << 5);
    end
  endfunction
  reg [31:0] rl = 32'h1234_5678, rr = 32'h9abc_def1, rs = 32'h0bad_f00d, rp = 32'h2468_ace0;

  // Inputs: each stream walks its own pixel index 0 .. FRAMES W H - 1 (the harness's own variables, updated in
  // its clocked block only).
  integer li = 0, ri = 0;
  wire l_sent = left_valid && left_ready;
  wire r_sent = right_valid && right_ready;
  reg        left_valid = 1'b0, right_valid = 1'b0;
  wire       left_ready, right_ready;
  reg  [7:0] left_data = 8'd0, right_data = 8'd0;
  reg        left_sop = 1'b0, left_eop = 1'b0, right_sop = 1'b0, right_eop = 1'b0;
  wire [15:0] cfg_width = WIDTH;
  wire [15:0] cfg_height = HEIGHT;
  reg        disp_ready = 1'b0;
  wire [15:0] disp_data;
  wire       disp_invalid, disp_valid, disp_sop, disp_eop, status_error;
  wire [7:0] status_code;

  // A pixel of image column x: the right image is the left one 3 columns on.
  function [7:0] pixel;
    input integer index;
    integer x;
    begin
      x = index % WIDTH;
      pixel = ((index / WIDTH) * 37 + x * 11 + (x * x) % 23) & 8'hff;
    end
  endfunction

  stereo_top #(.WINDOW(WINDOW), .DISPARITIES(DISPARITIES), .PARALLEL_UNITS(PARALLEL_UNITS), .MAX_WIDTH(MAX_WIDTH),
               .COST(COST), .CENSUS_WINDOW(CENSUS_WINDOW), .LR_CHECK(LR_CHECK), .MEDIAN(MEDIAN),
               .AGGREGATION(AGGREGATION), .SGM_PATHS(SGM_PATHS)) dut (
    .clk(clk), .reset(reset),
    .left_data(left_data), .left_valid(left_valid), .left_ready(left_ready), .left_sop(left_sop),
    .left_eop(left_eop),
    .right_data(right_data), .right_valid(right_valid), .right_ready(right_ready), .right_sop(right_sop),
    .right_eop(right_eop),
    .cfg_width(cfg_width), .cfg_height(cfg_height),
    .disp_data(disp_data), .disp_invalid(disp_invalid), .disp_valid(disp_valid), .disp_ready(disp_ready),
    .disp_sop(disp_sop), .disp_eop(disp_eop), .status_error(status_error), .status_code(status_code));

  integer cycle = 0, idle = 0, beats = 0, packets = 0;
  always @(posedge clk) begin
    cycle <= cycle + 1;
    if (cycle == 3) reset <= 1'b0;
    if (!reset) begin
      // Inputs: a beat is held until taken; a new one is offered (or not, a gap) after each transfer.
      if (l_sent) li = li + 1;
      if (r_sent) ri = ri + 1;
      rl = next_rand(rl);
      rr = next_rand(rr);
      rs = next_rand(rs);
      left_valid  <= (left_valid && !l_sent) || (li < FRAMES * WIDTH * HEIGHT && rl[7:0] >= GAP);
      right_valid <= (right_valid && !r_sent) || (ri < FRAMES * WIDTH * HEIGHT && rr[7:0] >= GAP);
      // Every input register changes after the edge (non-blocking), as a registered source's would.
      left_data   <= pixel(li);
      left_sop    <= (li % (WIDTH * HEIGHT)) == 0;
      left_eop    <= (li % (WIDTH * HEIGHT)) == WIDTH * HEIGHT - 1;
      right_sop   <= (ri % (WIDTH * HEIGHT)) == 0;
      right_eop   <= (ri % (WIDTH * HEIGHT)) == WIDTH * HEIGHT - 1;
      right_data  <= pixel(ri + 3 - 3 * ((ri % WIDTH) + 3 >= WIDTH));
      disp_ready  <= rs[7:0] >= STALL;
      if (disp_valid && disp_ready) begin
        beats = beats + 1;
        idle = 0;
        if (disp_eop) packets = packets + 1;
      end else begin
        idle = idle + 1;
      end
      if (packets == FRAMES) begin
        $display("harness: done, %0d output beats in %0d packets, %0d cycles, status %0d", beats, packets, cycle,
                 status_code);
        $finish;
      end
      if (idle > WATCHDOG) begin
        $display("harness: watchdog, no output beat for %0d cycles (%0d beats, %0d packets; %0d and %0d input beats, status %0d)",
                 idle, beats, packets, li, ri, status_code);
        $fatal(1);
      end
    end
  end
endmodule
