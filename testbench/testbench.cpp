#include "testbench.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include "disparity_sink.hpp"
#include "dut_wires.hpp"
#include "hdl_cosim.hpp"
#include "pixel_source.hpp"
#include "timing.hpp"

namespace tb {

namespace {

using Wires = DutWires;
using Bool = sc_core::sc_signal<bool>;

// A source drives one pixel interface (and, on the left, the frame size).
void connect(PixelSource& source, sc_core::sc_clock& clk, Bool& reset, sc_core::sc_signal<std::uint8_t>& data,
             Bool& valid, Bool& ready, Bool& sop, Bool& eop, sc_core::sc_signal<std::uint16_t>& cfg_width,
             sc_core::sc_signal<std::uint16_t>& cfg_height) {
  source.clk(clk);
  source.reset(reset);
  source.data(data);
  source.valid(valid);
  source.ready(ready);
  source.sop(sop);
  source.eop(eop);
  source.cfg_width(cfg_width);
  source.cfg_height(cfg_height);
}

// A monitor watches one interface: its payload (data and flag) and its handshake and framing.
template <typename Data>
void watch(StreamMonitor<Data>& monitor, sc_core::sc_clock& clk, Bool& reset, sc_core::sc_signal<Data>& data,
           Bool& flag, Bool& valid, Bool& ready, Bool& sop, Bool& eop) {
  monitor.clk(clk);
  monitor.reset(reset);
  monitor.data(data);
  monitor.flag(flag);
  monitor.valid(valid);
  monitor.ready(ready);
  monitor.sop(sop);
  monitor.eop(eop);
}

std::vector<SourceFrame> sourceFrames(const std::vector<Frame>& frames, bool left) {
  std::vector<SourceFrame> out;
  for (const Frame& f : frames) {
    const cv::Mat1b& img = left ? f.left : f.right;
    out.push_back({img.ptr<std::uint8_t>(0), img.cols, img.rows});
  }
  return out;
}

}  // namespace

std::size_t SimResult::firstCompleteFrame() const {
  std::size_t f = 0;
  while (f < abandoned.size() && abandoned[f]) ++f;
  return f;
}

long long SimResult::cyclesPerFrame() const {
  const std::size_t f = firstCompleteFrame();
  return f < timing.size() ? timing[f].last_output - timing[f].first_input : 0;
}

int SimResult::abandonedFrames() const {
  int n = 0;
  for (bool a : abandoned) n += a ? 1 : 0;
  return n;
}

long long SimResult::steadyStateCyclesPerFrame() const {
  if (!steadyStateMeasuredBackToBack()) return cyclesPerFrame();
  return (timing.back().last_output - timing.front().last_output) / static_cast<long long>(timing.size() - 1);
}

bool SimResult::steadyStateMeasuredBackToBack() const {
  if (timing.size() < 2 || abandonedFrames() > 0) return false;
  for (const stereo::DisparityMap& m : outputs)
    if (m.value.size() != outputs.front().value.size()) return false;
  return true;
}

SimResult runSimulation(const SimOptions& options, const std::vector<Frame>& frames) {
  const stereo::PipelineConfig& config = options.config;
  config.validate();
  for (const Frame& f : frames) {
    config.validateFrame(f.left.cols, f.left.rows);
    if (f.left.size() != f.right.size() || !f.left.isContinuous() || !f.right.isContinuous())
      throw stereo::ConfigError("left and right frames must have the same size");
  }
  const sc_core::sc_time period(1000.0 / options.clock_mhz, sc_core::SC_NS);

  std::vector<stereo::DisparityMap> expected;
  std::vector<long long> beats;
  int max_width = 0;
  for (const Frame& f : frames) {
    expected.push_back(f.expected);
    beats.push_back(static_cast<long long>(f.left.total()));
    max_width = std::max(max_width, f.left.cols);
  }

  SimResult result;
  Scoreboard scoreboard(expected);
  // Cycle at which each input pixel of each frame moved, per side; a pixel pair counts from the later one.
  std::vector<std::vector<long long>> left_cycles, right_cycles;
  for (long long n : beats) {
    left_cycles.emplace_back(static_cast<std::size_t>(n), -1);
    right_cycles.emplace_back(static_cast<std::size_t>(n), -1);
  }
  long long last_activity = 0;

  sc_core::sc_clock clk("clk", period, 0.5, sc_core::SC_ZERO_TIME, true);
  Wires w;
  rtl::StereoTop dut("dut", config);
  PixelSource left_source("left_source", sourceFrames(frames, true), options.input_gap_probability,
                          options.seed * 2 + 1);
  PixelSource right_source("right_source", sourceFrames(frames, false), options.input_gap_probability,
                           options.seed * 2 + 2);
  DisparitySink sink("sink", options.output_stall_probability, options.seed * 2 + 3);
  StreamMonitor<std::uint8_t> left_monitor(
      "left_monitor", beats, period,
      [&](long long cycle, int f, long long i, std::uint8_t, bool) {
        left_cycles[static_cast<std::size_t>(f)][static_cast<std::size_t>(i)] = cycle;
        last_activity = cycle;
      },
      result.violations);
  StreamMonitor<std::uint8_t> right_monitor(
      "right_monitor", beats, period,
      [&](long long cycle, int f, long long i, std::uint8_t, bool) {
        right_cycles[static_cast<std::size_t>(f)][static_cast<std::size_t>(i)] = cycle;
        last_activity = cycle;
      },
      result.violations);
  StreamMonitor<std::uint16_t> disp_monitor(
      "disp_monitor", beats, period,
      [&](long long cycle, int f, long long i, std::uint16_t data, bool invalid) {
        scoreboard.onOutput(cycle, f, i, data, invalid);
        last_activity = cycle;
      },
      result.violations);

  // --model hdl: the Verilated stereo_top drives the testbench; the SystemC model stays elaborated (for its
  // resource estimate) on a clock that never ticks. --model lockstep: both run; the HDL's outputs go to `shadow`.
  const bool systemc_runs = options.model != Model::kHdl;
  Wires shadow("shadow_");
  sc_core::sc_signal<bool> parked_clk("parked_clk");
  if (systemc_runs) bindDut(dut, clk, w, w);
  else bindDut(dut, parked_clk, w, shadow);
  std::unique_ptr<HdlCoSim> hdl;
  if (options.model != Model::kSystemC)
    hdl = std::make_unique<HdlCoSim>(config, clk, w, systemc_runs ? shadow : w, systemc_runs ? &w : nullptr,
                                     options.lockstep_tamper, true);

  connect(left_source, clk, w.reset, w.left_data, w.left_valid, w.left_ready, w.left_sop, w.left_eop, w.cfg_width,
          w.cfg_height);
  connect(right_source, clk, w.reset, w.right_data, w.right_valid, w.right_ready, w.right_sop, w.right_eop,
          w.right_cfg_width, w.right_cfg_height);
  sink.clk(clk);
  sink.ready(w.disp_ready);
  watch(left_monitor, clk, w.reset, w.left_data, w.no_flag, w.left_valid, w.left_ready, w.left_sop, w.left_eop);
  watch(right_monitor, clk, w.reset, w.right_data, w.no_flag, w.right_valid, w.right_ready, w.right_sop,
        w.right_eop);
  watch(disp_monitor, clk, w.reset, w.disp_data, w.disp_invalid, w.disp_valid, w.disp_ready, w.disp_sop,
        w.disp_eop);

  sc_core::sc_trace_file* vcd = nullptr;
  if (!options.vcd_path.empty()) {
    std::string base = options.vcd_path;
    if (base.size() > 4 && base.compare(base.size() - 4, 4, ".vcd") == 0) base.resize(base.size() - 4);
    vcd = sc_core::sc_create_vcd_trace_file(base.c_str());
    vcd->set_time_unit(1.0, sc_core::SC_NS);
    if (systemc_runs) dut.trace(vcd);
    if (hdl) hdl->trace(vcd);
  }

  // The watchdog: the longest silence a correct run can show is the first output's wait, about D / P slots for
  // each of r + 1 lines plus the pipeline, stretched by gaps and stalls.
  const double slowdown = 1.0 / std::max(0.05, (1.0 - options.input_gap_probability)) /
                          std::max(0.05, (1.0 - options.output_stall_probability));
  const long long watchdog =
      options.watchdog_cycles > 0
          ? options.watchdog_cycles
          : static_cast<long long>(slowdown * 4.0 *
                                   (static_cast<double>(config.sweeps()) * (config.sad.radius() + 2) * max_width +
                                    rtl::Timing::pipelineLatency(config))) +
                1000;

  const auto t0 = std::chrono::steady_clock::now();
  auto last_progress = t0;
  w.reset.write(true);
  sc_core::sc_start(2 * period);  // two cycles of reset
  w.reset.write(false);
  const long long chunk = std::min<long long>(4096, std::max<long long>(64, watchdog / 4));
  long long cycle = 2;
  bool reset_done = options.reset_at_cycle < 0;
  while (!scoreboard.complete()) {
    if (!reset_done && cycle >= options.reset_at_cycle) {
      // Reset mid-run: every frame whose output is not complete is lost; the sources restart together at the first
      // frame neither had begun, and the monitors expect that frame next.
      reset_done = true;
      const std::size_t resume = std::max(left_source.nextWholeFrame(), right_source.nextWholeFrame());
      for (std::size_t f = disp_monitor.frame(); f < std::min(resume, frames.size()); ++f)
        scoreboard.abandon(static_cast<int>(f));
      left_source.restartAt(resume);
      right_source.restartAt(resume);
      left_monitor.resyncTo(resume);
      right_monitor.resyncTo(resume);
      disp_monitor.resyncTo(resume);
      w.reset.write(true);
      sc_core::sc_start(static_cast<double>(options.reset_cycles) * period);
      cycle += options.reset_cycles;
      w.reset.write(false);
      last_activity = cycle;
      continue;
    }
    long long step = chunk;
    if (!reset_done) step = std::min(step, std::max(1LL, options.reset_at_cycle - cycle));
    if (vcd != nullptr && options.vcd_cycles > 0) step = std::min(step, std::max(1LL, options.vcd_cycles - cycle));
    sc_core::sc_start(static_cast<double>(step) * period);
    cycle += step;
    if (hdl && hdl->diverged()) break;  // lockstep: the first divergence ends the run
    if (vcd != nullptr && options.vcd_cycles > 0 && cycle >= options.vcd_cycles) {
      sc_core::sc_close_vcd_trace_file(vcd);
      vcd = nullptr;
    }
    if (!scoreboard.complete() && cycle - last_activity > watchdog) {
      result.watchdog_fired = true;
      break;
    }
    if (options.progress) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_progress > std::chrono::milliseconds(500)) {
        last_progress = now;
        std::fprintf(stderr, "\rstereo_tb: %lld cycles, %lld / %lld output pixels", cycle, scoreboard.received(),
                     scoreboard.expectedBeats());
      }
    }
  }
  // Run on long enough for an extra beat to show.
  if (!result.watchdog_fired && !(hdl && hdl->diverged())) {
    sc_core::sc_start(static_cast<double>(2 * rtl::Timing::pipelineLatency(config) + 64) * period);
    cycle += 2 * rtl::Timing::pipelineLatency(config) + 64;
  }
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (options.progress) std::fprintf(stderr, "\r%70s\r", "");
  if (vcd != nullptr) sc_core::sc_close_vcd_trace_file(vcd);
  result.simulated_cycles = static_cast<long long>(sc_core::sc_time_stamp() / period);

  result.golden_mismatches = scoreboard.valueMismatches();
  result.validity_mismatches = scoreboard.validityMismatches();
  result.compared_pixels = scoreboard.received();
  result.missing_pixels = scoreboard.expectedBeats() - scoreboard.received();
  result.first_mismatches = scoreboard.firstMismatches();
  result.dut_error = w.status_error.read();
  result.dut_error_code = w.status_code.read();
  result.footprint = dut.footprint();
  result.model = options.model;
  if (hdl) {
    result.lockstep = hdl->lockstep();
    result.hdl_widths = hdl->widths();
    result.hdl_build_seconds = hdl->plugin().buildSeconds();
  }

  for (std::size_t f = 0; f < frames.size(); ++f) {
    result.outputs.push_back(scoreboard.output(static_cast<int>(f)));
    result.abandoned.push_back(scoreboard.abandoned(static_cast<int>(f)));
    FrameTiming t;
    if (result.abandoned.back()) {
      result.timing.push_back(t);
      continue;
    }
    const std::vector<long long>& out = scoreboard.outputCycles(static_cast<int>(f));
    const std::size_t n = out.size();
    auto pair_cycle = [&](std::size_t k) { return std::max(left_cycles[f][k], right_cycles[f][k]); };
    t.first_input = pair_cycle(0);
    t.last_input = pair_cycle(n - 1);
    t.first_output = out.front();
    t.last_output = out.back();
    const std::size_t lag = static_cast<std::size_t>(rtl::Timing::windowLag(config, frames[f].left.cols));
    for (std::size_t j = 0; j + lag < n; ++j) {
      if (out[j] < 0 || pair_cycle(j + lag) < 0) continue;
      const long long l = out[j] - pair_cycle(j + lag);
      t.latency_min = t.latency_min < 0 ? l : std::min(t.latency_min, l);
      t.latency_max = std::max(t.latency_max, l);
    }
    result.timing.push_back(t);
  }
  return result;
}

}  // namespace tb
