#include "vector_export.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/stat.h>

#include "hdl_model.hpp"
#include "stereo/cli.hpp"
#include "stereo/errors.hpp"
#include "synth/hdl_file_list.hpp"
#include "timing.hpp"

namespace tb {

namespace fs = std::filesystem;

namespace {

// The design files the bench compiles, as names inside hdl/: hdl/files.f's list in its order (leaves first), then
// the headers the modules include (every .vh in hdl/).
std::vector<std::string> designFiles(const std::string& hdl_dir) {
  std::vector<std::string> files;
  try {
    for (const std::string& f : synth::hdlDesignFiles(hdl_dir)) files.push_back(fs::path(f).filename().string());
  } catch (const stereo::InputError& e) {
    throw stereo::InputError(std::string("--export-vectors: ") + e.what());
  }
  std::vector<std::string> headers;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(hdl_dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".vh") headers.push_back(e.path().filename().string());
  std::sort(headers.begin(), headers.end());
  files.insert(files.end(), headers.begin(), headers.end());
  return files;
}

std::string hexLine(std::uint64_t high, std::uint64_t low, int bits) {
  // `bits` wide, as ceil(bits / 4) hex digits; high holds the bits above 64.
  const int digits = (bits + 3) / 4;
  std::string s(static_cast<std::size_t>(digits), '0');
  for (int d = 0; d < digits; ++d) {
    const int bit = 4 * d;
    const std::uint64_t nibble = bit < 64 ? (low >> bit) & 0xF : (high >> (bit - 64)) & 0xF;
    s[static_cast<std::size_t>(digits - 1 - d)] = "0123456789abcdef"[nibble];
  }
  return s;
}

std::ofstream openFor(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw stereo::InputError("--export-vectors: cannot write '" + path + "'");
  return out;
}

void closeOrThrow(std::ofstream& out, const std::string& path) {
  out.close();
  if (!out) throw stereo::InputError("--export-vectors: cannot write '" + path + "'");
}

const char* kRunIcarus = R"sh(#!/bin/sh
# Compiles the exported bench with Icarus Verilog (Verilog-2005, the assertions on) and runs it. Exit status: 0 the
# bench printed PASS, 1 it printed FAIL (or ended without a verdict), 2 iverilog is missing or the design does not
# compile. The log is icarus.log beside this script.
cd "$(dirname "$0")" || exit 2
if ! command -v iverilog >/dev/null 2>&1 || ! command -v vvp >/dev/null 2>&1; then
  echo "run_icarus.sh: iverilog/vvp not found (Debian: apt-get install iverilog)" >&2
  exit 2
fi
iverilog -g2005 -DSTEREO_ASSERTIONS -s tb_stereo_top -o tb_stereo_top.vvp -c files.f || exit 2
vvp -n tb_stereo_top.vvp > icarus.log 2>&1
cat icarus.log
if grep -q '^PASS' icarus.log && ! grep -q '^FAIL' icarus.log; then exit 0; fi
exit 1
)sh";

}  // namespace

void VectorRecorder::sample() {
  const DutWires& w = *wires_;
  auto side = [](const StreamWires<std::uint8_t>& s) {
    return (std::uint64_t{s.valid.read()} << 10) | (std::uint64_t{s.sop.read()} << 9) |
           (std::uint64_t{s.eop.read()} << 8) | s.data.read();
  };
  const std::uint64_t word = (std::uint64_t{w.reset.read()} << 55) | (std::uint64_t{w.disp.ready.read()} << 54) |
                             (side(w.left) << 43) | (side(w.right) << 32) |
                             (std::uint64_t{w.cfg_width.read()} << 16) | w.cfg_height.read();
  stimulus_.push_back(word);
}

void VectorRecorder::beat(int frame, long long index, const stereo::DisparityMap& expected) {
  const int width = expected.value.cols;
  ExpectedBeat b;
  b.frame = frame;
  b.x = static_cast<int>(index % width);
  b.y = static_cast<int>(index / width);
  b.invalid = expected.valid(b.y, b.x) == 0;
  b.data = b.invalid ? 0 : static_cast<std::uint16_t>(expected.value(b.y, b.x));
  b.sop = index == 0;
  b.eop = index == static_cast<long long>(expected.value.total()) - 1;
  if (beats_.empty() || beats_.back().frame != frame) ++frames_;
  beats_.push_back(b);
}

void checkExportDir(const std::string& dir, const stereo::PipelineConfig& config) {
  if (config.openCvMode())
    throw stereo::ConfigError("--export-vectors: the Verilog twin has no OpenCV mode (prefilter, texture, "
                              "uniqueness, sub-pixel); use --mode sad");
  if (config.sad.holeFill()) throw stereo::ConfigError("--export-vectors: the Verilog twin has no hole fill");
  if (config.sad.window < stereo::Limits::kMinWindow)
    throw stereo::ConfigError("--export-vectors: the Verilog twin's window is 3..31 (window " +
                              std::to_string(config.sad.window) + " runs in --model systemc)");
  if (dir.empty()) throw stereo::InputError("--export-vectors: the folder name is empty");
  try {
    stereo::OutputStage probe(dir);
  } catch (const stereo::InputError& e) {
    throw stereo::InputError(std::string("--export-vectors: ") + e.what());
  }
}

std::string testbenchVerilog(const ExportedRun& run, long long cycles, long long beats) {
  const stereo::PipelineConfig& c = run.config;
  const long long drain = 4LL * rtl::Timing::latencyCycles(c) + 1000;
  char clock[32];
  std::snprintf(clock, sizeof clock, "%.6g", 1000.0 / run.clock_mhz);
  std::ostringstream v;
  v << R"v(// tb_stereo_top: replays a stereo_tb run on stereo_top cycle for cycle and checks every output beat against the
// run's expected beats. Written by stereo_tb --export-vectors; plain Verilog-2005 ($readmemh, no DPI, no
// SystemVerilog). Run it from this folder (the .hex files are read from the working directory).
//
// stimulus.hex: one line per rising edge, the inputs stereo_top samples at that edge, MSB first:
//   reset, disp_ready, left_valid, left_sop, left_eop, left_data[7:0], right_valid, right_sop, right_eop,
//   right_data[7:0], cfg_width[15:0], cfg_height[15:0]
// (the sources' gaps, the sink's stalls and any reset mid-run are in it). Each line is applied half a period before
// its edge. After the last line: reset low, valid low, disp_ready high.
// expected.hex: one line per output beat (a rising edge with disp_valid and disp_ready high, reset low), MSB first:
//   frame[15:0], x[15:0], y[15:0], data[15:0], 1'b0, invalid, sop, eop
// with the golden model's value (data 0 on an invalid beat).
//
// One verdict line: FAIL at the first beat that differs (its index, frame, x, y, what was expected, what came),
// at a beat beyond the expected ones, at an X or Z on any output from the edge after the first reset on, when
// beats are still missing DRAIN_CYCLES after the stimulus ends (timeout), or when the final status_error /
// status_code differ from the run's; else PASS. Then $finish.
`timescale 1ns / 1ps
module tb_stereo_top;
  // The run's configuration (stereo_top's parameters).
  parameter integer WINDOW         = )v" << c.sad.window << R"v(;
  parameter integer DISPARITIES    = )v" << c.sad.disparities << R"v(;
  parameter integer PARALLEL_UNITS = )v" << c.parallel_units << R"v(;
  parameter integer MAX_WIDTH      = )v" << c.max_width << R"v(;
  parameter integer COST           = )v" << (c.sad.census() ? 1 : 0) << R"v(;
  parameter integer CENSUS_WINDOW  = )v" << (c.sad.census() ? c.sad.census_window : 5) << R"v(;
  parameter integer LR_CHECK       = )v" << (c.sad.lrCheck() ? c.sad.lr_check : -1) << R"v(;
  parameter integer MEDIAN         = )v" << (c.sad.medianFilter() ? c.sad.median : 0) << R"v(;
  parameter integer AGGREGATION    = )v" << (c.sad.sgm() ? 1 : 0) << R"v(;
  parameter integer SGM_PATHS      = )v" << c.sad.sgm_paths << R"v(;
  parameter integer SGM_P1         = )v" << c.sad.sgm_p1 << R"v(;
  parameter integer SGM_P2         = )v" << c.sad.sgm_p2 << R"v(;
  // The vectors: stimulus lines, expected beats, and how long the bench waits for missing beats after the stimulus.
  parameter integer CYCLES       = )v" << cycles << R"v(;
  parameter integer BEATS        = )v" << beats << R"v(;
  parameter integer DRAIN_CYCLES = )v" << drain << R"v(;
  parameter real    CLOCK_PERIOD = )v" << clock << R"v(;  // ns
  // The run's status outputs after its last cycle.
  parameter integer STATUS_ERROR = )v" << (run.status_error ? 1 : 0) << R"v(;
  parameter integer STATUS_CODE  = )v" << run.status_code << R"v(;

  localparam integer STIMULUS_BITS = )v" << kStimulusBits << R"v(;
  localparam integer BEAT_BITS     = )v" << kBeatBits << R"v(;
  localparam integer BEAT_WORDS    = BEATS > 0 ? BEATS : 1;

  reg [STIMULUS_BITS-1:0] stimulus [0:CYCLES-1];
  reg [BEAT_BITS-1:0]     expected [0:BEAT_WORDS-1];

  reg        clk = 1'b0;
  reg        reset = 1'b1;
  reg  [7:0] left_data = 8'd0, right_data = 8'd0;
  reg        left_valid = 1'b0, left_sop = 1'b0, left_eop = 1'b0;
  reg        right_valid = 1'b0, right_sop = 1'b0, right_eop = 1'b0;
  reg [15:0] cfg_width = 16'd0, cfg_height = 16'd0;
  reg        disp_ready = 1'b0;
  wire        left_ready, right_ready;
  wire [15:0] disp_data;
  wire        disp_invalid, disp_valid, disp_sop, disp_eop;
  wire        status_error;
  wire  [7:0] status_code;

  stereo_top #(
    .WINDOW        (WINDOW),
    .DISPARITIES   (DISPARITIES),
    .PARALLEL_UNITS(PARALLEL_UNITS),
    .MAX_WIDTH     (MAX_WIDTH),
    .COST          (COST),
    .CENSUS_WINDOW (CENSUS_WINDOW),
    .LR_CHECK      (LR_CHECK),
    .MEDIAN        (MEDIAN),
    .AGGREGATION   (AGGREGATION),
    .SGM_PATHS     (SGM_PATHS),
    .SGM_P1        (SGM_P1),
    .SGM_P2        (SGM_P2)
  ) dut (
    .clk         (clk),
    .reset       (reset),
    .left_data   (left_data),
    .left_valid  (left_valid),
    .left_ready  (left_ready),
    .left_sop    (left_sop),
    .left_eop    (left_eop),
    .right_data  (right_data),
    .right_valid (right_valid),
    .right_ready (right_ready),
    .right_sop   (right_sop),
    .right_eop   (right_eop),
    .cfg_width   (cfg_width),
    .cfg_height  (cfg_height),
    .disp_data   (disp_data),
    .disp_invalid(disp_invalid),
    .disp_valid  (disp_valid),
    .disp_ready  (disp_ready),
    .disp_sop    (disp_sop),
    .disp_eop    (disp_eop),
    .status_error(status_error),
    .status_code (status_code)
  );

  always #(CLOCK_PERIOD / 2.0) clk = ~clk;

  integer   cycle = 0;     // rising edges so far
  integer   beat = 0;      // output beats so far
  reg       armed = 1'b0;  // a reset has been sampled: every output must be known from the next edge on
  reg [BEAT_BITS-1:0] want;
  reg [8*12-1:0] unknown;  // the first output holding an X or Z

  // The inputs of edge k.
  task apply;
    input integer k;
    begin
      if (k < CYCLES)
        {reset, disp_ready, left_valid, left_sop, left_eop, left_data, right_valid, right_sop, right_eop, right_data,
         cfg_width, cfg_height} = stimulus[k];
      else begin
        reset = 1'b0;
        disp_ready = 1'b1;
        left_valid = 1'b0;
        right_valid = 1'b0;
      end
    end
  endtask

  initial begin
    $readmemh("stimulus.hex", stimulus);
    if (BEATS > 0) $readmemh("expected.hex", expected);
    apply(0);
  end

  always @(negedge clk) apply(cycle);

  // At each edge the outputs still show the previous edge's state (the design's registers use nonblocking
  // assignments): the bench sees what a synchronous sink sees.
  always @(posedge clk) begin
    if (armed) begin
      unknown = 0;
      if (^disp_data === 1'bx) unknown = "disp_data";
      else if (^disp_invalid === 1'bx) unknown = "disp_invalid";
      else if (^disp_valid === 1'bx) unknown = "disp_valid";
      else if (^disp_sop === 1'bx) unknown = "disp_sop";
      else if (^disp_eop === 1'bx) unknown = "disp_eop";
      else if (^left_ready === 1'bx) unknown = "left_ready";
      else if (^right_ready === 1'bx) unknown = "right_ready";
      else if (^status_error === 1'bx) unknown = "status_error";
      else if (^status_code === 1'bx) unknown = "status_code";
      if (unknown != 0) begin
        $display("FAIL: X/Z on output %0s at cycle %0d (after %0d of %0d beats): disp_data %b disp_invalid %b disp_valid %b disp_sop %b disp_eop %b left_ready %b right_ready %b status_error %b status_code %b",
                 unknown, cycle, beat, BEATS, disp_data, disp_invalid, disp_valid, disp_sop, disp_eop, left_ready,
                 right_ready, status_error, status_code);
        $finish;
      end
    end
    if (!reset && disp_valid && disp_ready) begin
      if (beat >= BEATS) begin
        $display("FAIL: extra beat %0d at cycle %0d (the run put out %0d): data %0d invalid %b sop %b eop %b",
                 beat, cycle, BEATS, disp_data, disp_invalid, disp_sop, disp_eop);
        $finish;
      end
      want = expected[beat];
      if ({disp_data, disp_invalid, disp_sop, disp_eop} !== {want[19:4], want[2:0]}) begin
        $display("FAIL: beat %0d (frame %0d, x %0d, y %0d) at cycle %0d: expected data %0d invalid %b sop %b eop %b, got data %0d invalid %b sop %b eop %b",
                 beat, want[67:52], want[51:36], want[35:20], cycle, want[19:4], want[2], want[1], want[0],
                 disp_data, disp_invalid, disp_sop, disp_eop);
        $finish;
      end
      beat = beat + 1;
    end
    if (reset) armed = 1'b1;
    cycle = cycle + 1;
    if (cycle >= CYCLES && beat == BEATS) begin
      if (status_error !== STATUS_ERROR[0] || status_code !== STATUS_CODE[7:0]) begin
        $display("FAIL: status_error %b status_code %0d after %0d cycles, the run ended with %0d and %0d", status_error,
                 status_code, cycle, STATUS_ERROR, STATUS_CODE);
        $finish;
      end
      $display("PASS: tb_stereo_top: %0d beats as expected over %0d cycles, no X or Z on any output", BEATS, cycle);
      $finish;
    end
    if (cycle >= CYCLES + DRAIN_CYCLES) begin
      want = expected[beat];
      $display("FAIL: timeout: %0d of %0d beats after %0d cycles; beat %0d (frame %0d, x %0d, y %0d) never came",
               beat, BEATS, cycle, beat, want[67:52], want[51:36], want[35:20]);
      $finish;
    end
  end

endmodule
)v";
  return v.str();
}

std::vector<std::string> writeVectors(const std::string& dir, const VectorRecorder& recorder, const ExportedRun& run,
                                      const std::string& hdl_dir_given) {
  const std::string hdl_dir = hdl_dir_given.empty() ? hdl::defaultToolchain().hdl_dir : hdl_dir_given;
  stereo::OutputStage stage(dir);
  const std::vector<std::string> files = designFiles(hdl_dir);
  const fs::path design = fs::path(dir) / "hdl";
  std::error_code ec;
  fs::create_directories(design, ec);
  if (ec) throw stereo::InputError("--export-vectors: cannot create '" + design.string() + "'");
  for (const std::string& f : files) {
    const std::string temp = stage.stage((design / f).string());
    fs::copy_file(fs::path(hdl_dir) / f, temp, fs::copy_options::overwrite_existing, ec);
    if (ec) throw stereo::InputError("--export-vectors: cannot copy '" + (fs::path(hdl_dir) / f).string() + "'");
  }

  const std::string list_path = stage.stage("files.f");
  std::ofstream list = openFor(list_path);
  list << "+incdir+hdl\n";
  for (const std::string& f : files)
    if (fs::path(f).extension() == ".v") list << "hdl/" << f << "\n";
  list << "tb_stereo_top.v\n";
  closeOrThrow(list, list_path);

  const std::string stim_path = stage.stage("stimulus.hex");
  std::ofstream stim = openFor(stim_path);
  for (std::uint64_t word : recorder.stimulus()) stim << hexLine(0, word, kStimulusBits) << '\n';
  closeOrThrow(stim, stim_path);

  const std::string beats_path = stage.stage("expected.hex");
  std::ofstream beats = openFor(beats_path);
  for (const ExpectedBeat& b : recorder.beats()) {
    const std::uint64_t high = static_cast<std::uint64_t>(b.frame & 0xFFFF) >> 12;
    const std::uint64_t low = (static_cast<std::uint64_t>(b.frame & 0xFFF) << 52) |
                              (static_cast<std::uint64_t>(b.x & 0xFFFF) << 36) |
                              (static_cast<std::uint64_t>(b.y & 0xFFFF) << 20) |
                              (static_cast<std::uint64_t>(b.data) << 4) | (std::uint64_t{b.invalid} << 2) |
                              (std::uint64_t{b.sop} << 1) | std::uint64_t{b.eop};
    beats << hexLine(high, low, kBeatBits) << '\n';
  }
  closeOrThrow(beats, beats_path);

  const std::string bench_path = stage.stage("tb_stereo_top.v");
  std::ofstream bench = openFor(bench_path);
  bench << testbenchVerilog(run, static_cast<long long>(recorder.stimulus().size()),
                            static_cast<long long>(recorder.beats().size()));
  closeOrThrow(bench, bench_path);

  const std::string script_path = stage.stage("run_icarus.sh");
  std::ofstream script = openFor(script_path);
  script << kRunIcarus;
  closeOrThrow(script, script_path);
  ::chmod(script_path.c_str(), 0755);

  stage.commit();
  return {(fs::path(dir) / "tb_stereo_top.v").string(), (fs::path(dir) / "run_icarus.sh").string()};
}

}  // namespace tb
