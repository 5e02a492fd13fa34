#include "testbench.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "disparity_sink.hpp"
#include "dut_wires.hpp"
#include "fault_injector.hpp"
#include "pixel_source.hpp"
#include "timing.hpp"

namespace tb {

namespace {

// Cycles of reset before the first frame.
constexpr int kInitialResetCycles = 2;
// The simulation advances in steps of at most this many cycles (the watchdog and a mid-run reset are checked
// between steps), and at least kMinStepCycles unless something is due sooner.
constexpr long long kMaxStepCycles = 4096;
constexpr long long kMinStepCycles = 64;
// After the last expected beat the run goes on for 2 L + this many cycles, so one beat too many is seen.
constexpr long long kExtraBeatWindowCycles = 64;

// Every signal between the testbench and the DUT (dut_wires.hpp).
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

// The configuration and every frame must be ones the pipeline can take.
void checkFrames(const stereo::PipelineConfig& config, const std::vector<Frame>& frames) {
  config.validate();
  for (const Frame& f : frames) {
    config.validateFrame(f.left.cols, f.left.rows);
    if (f.left.size() != f.right.size() || !f.left.isContinuous() || !f.right.isContinuous())
      throw stereo::ConfigError("left and right frames must have the same size");
  }
}

std::vector<long long> beatsPerFrame(const std::vector<Frame>& frames) {
  std::vector<long long> beats;
  for (const Frame& f : frames) beats.push_back(static_cast<long long>(f.left.total()));
  return beats;
}

std::vector<stereo::DisparityMap> expectedMaps(const std::vector<Frame>& frames) {
  std::vector<stereo::DisparityMap> expected;
  for (const Frame& f : frames) expected.push_back(f.expected);
  return expected;
}

// The elaborated testbench: clock, wires, DUT, sources, sink, the three monitors and the scoreboard, plus the
// cycle of every input beat (for the latency figures) and of the last beat on any interface (for the watchdog).
class Bench {
 public:
  Bench(const SimOptions& options, const std::vector<Frame>& frames, std::vector<Violation>& violations)
      : options_(options),
        frames_(frames),
        period_(1000.0 / options.clock_mhz, sc_core::SC_NS),
        beats_(beatsPerFrame(frames)),
        expected_(expectedMaps(frames)),
        scoreboard_(expected_),
        clk_("clk", period_, 0.5, sc_core::SC_ZERO_TIME, true),
        dut_("dut", options.config),
        left_source_("left_source", sourceFrames(frames, true), options.input_gap_probability,
                     options.seed * 2 + 1),
        right_source_("right_source", sourceFrames(frames, false), options.input_gap_probability,
                      options.seed * 2 + 2),
        sink_("sink", options.output_stall_probability, options.seed * 2 + 3),
        left_monitor_("left_monitor", beats_, period_, inputRecorder(left_cycles_), violations),
        right_monitor_("right_monitor", beats_, period_, inputRecorder(right_cycles_), violations),
        disp_monitor_(
            "disp_monitor", beats_, period_,
            [this](long long cycle, int f, long long i, std::uint16_t data, bool invalid) {
              scoreboard_.onOutput(cycle, f, i, data, invalid);
              last_activity_ = cycle;
            },
            violations) {
    if (options.output_fault.kind != OutputFault::Kind::kNone)
      injector_ = std::make_unique<FaultInjector>("fault_injector", options.output_fault, period_);
    for (long long n : beats_) {
      left_cycles_.emplace_back(static_cast<std::size_t>(n), -1);
      right_cycles_.emplace_back(static_cast<std::size_t>(n), -1);
    }
    bindDut();
    bindTestbench();
    openTrace();
  }

  // Runs until every expected beat has come out or the watchdog fires, then long enough for an extra beat to
  // show; false when the watchdog fired.
  bool run(long long watchdog);
  void collect(SimResult& result);
  double wallSeconds() const { return wall_seconds_; }

 private:
  StreamMonitor<std::uint8_t>::BeatCallback inputRecorder(std::vector<std::vector<long long>>& cycles);
  void bindDut();
  void bindTestbench();
  void openTrace();
  void advance(long long cycles);
  void resetMidRun();
  void stopTraceAt(long long limit);
  FrameTiming frameTiming(std::size_t f) const;

  const SimOptions& options_;
  const std::vector<Frame>& frames_;
  const sc_core::sc_time period_;
  const std::vector<long long> beats_;
  const std::vector<stereo::DisparityMap> expected_;
  Scoreboard scoreboard_;
  // Cycle at which each input pixel of each frame moved, per side; a pixel pair counts from the later one.
  std::vector<std::vector<long long>> left_cycles_, right_cycles_;
  long long last_activity_ = 0;
  long long cycle_ = 0;
  long long watchdog_cycle_ = -1;
  double wall_seconds_ = 0.0;

  sc_core::sc_clock clk_;
  Wires w_;
  rtl::StereoTop dut_;
  PixelSource left_source_, right_source_;
  DisparitySink sink_;
  StreamMonitor<std::uint8_t> left_monitor_, right_monitor_;
  StreamMonitor<std::uint16_t> disp_monitor_;
  std::unique_ptr<FaultInjector> injector_;  // test-only, see SimOptions::output_fault
  // --model hdl/lockstep (hdl_cosim.hpp): the Verilated stereo_top; its outputs in lockstep (or the parked SystemC
  // model's with --model hdl) go to shadow_; parked_clk_ never ticks.
  Wires shadow_{"shadow_"};
  sc_core::sc_signal<bool> parked_clk_{"parked_clk"};
  std::unique_ptr<HdlCoSim> hdl_;
  sc_core::sc_trace_file* vcd_ = nullptr;
};

}  // namespace

long long watchdogLimit(const SimOptions& options, int max_width) {
  if (options.watchdog_cycles > 0) return options.watchdog_cycles;
  // The longest silence a correct run can show is the first output's wait, about D / P slots for each of r + 1
  // lines plus the pipeline, stretched by gaps and stalls.
  const double slowdown = 1.0 / std::max(kWatchdogMinPassRate, 1.0 - options.input_gap_probability) /
                          std::max(kWatchdogMinPassRate, 1.0 - options.output_stall_probability);
  const stereo::PipelineConfig& c = options.config;
  const double first_output_wait = static_cast<double>(c.sweeps()) * (c.sad.radius() + 2) * max_width +
                                   static_cast<double>(rtl::Timing::pipelineLatency(c));
  return static_cast<long long>(slowdown * kWatchdogMargin * first_output_wait) + kWatchdogSlackCycles;
}

namespace {

StreamMonitor<std::uint8_t>::BeatCallback Bench::inputRecorder(std::vector<std::vector<long long>>& cycles) {
  return [this, &cycles](long long cycle, int f, long long i, std::uint8_t, bool) {
    cycles[static_cast<std::size_t>(f)][static_cast<std::size_t>(i)] = cycle;
    last_activity_ = cycle;
  };
}

void Bench::bindDut() {
  if (options_.model != Model::kSystemC) {
    // --model hdl: the Verilated stereo_top drives the testbench; the SystemC model stays elaborated (for its
    // resource estimate) on a clock that never ticks. --model lockstep: both run on the same inputs.
    if (injector_) throw std::logic_error("SimOptions::output_fault applies to the SystemC model alone");
    const bool lockstep = options_.model == Model::kLockstep;
    if (lockstep) tb::bindDut(dut_, clk_, w_, w_);
    else tb::bindDut(dut_, parked_clk_, w_, shadow_);
    hdl_ = std::make_unique<HdlCoSim>(options_.config, clk_, w_, lockstep ? shadow_ : w_, lockstep ? &w_ : nullptr,
                                      options_.lockstep_tamper, true);
    return;
  }
  dut_.clk(clk_);
  dut_.reset(w_.reset);
  dut_.left_data(w_.left_data);
  dut_.left_valid(w_.left_valid);
  dut_.left_ready(w_.left_ready);
  dut_.left_sop(w_.left_sop);
  dut_.left_eop(w_.left_eop);
  dut_.right_data(w_.right_data);
  dut_.right_valid(w_.right_valid);
  dut_.right_ready(w_.right_ready);
  dut_.right_sop(w_.right_sop);
  dut_.right_eop(w_.right_eop);
  dut_.cfg_width(w_.cfg_width);
  dut_.cfg_height(w_.cfg_height);
  dut_.status_error(w_.status_error);
  dut_.status_code(w_.status_code);
  if (!injector_) {
    dut_.disp_data(w_.disp_data);
    dut_.disp_invalid(w_.disp_invalid);
    dut_.disp_valid(w_.disp_valid);
    dut_.disp_ready(w_.disp_ready);
    dut_.disp_sop(w_.disp_sop);
    dut_.disp_eop(w_.disp_eop);
    return;
  }
  dut_.disp_data(w_.dut_disp_data);
  dut_.disp_invalid(w_.dut_disp_invalid);
  dut_.disp_valid(w_.dut_disp_valid);
  dut_.disp_ready(w_.dut_disp_ready);
  dut_.disp_sop(w_.dut_disp_sop);
  dut_.disp_eop(w_.dut_disp_eop);
  FaultInjector& f = *injector_;
  f.clk(clk_);
  f.dut_data(w_.dut_disp_data);
  f.dut_invalid(w_.dut_disp_invalid);
  f.dut_valid(w_.dut_disp_valid);
  f.dut_ready(w_.dut_disp_ready);
  f.dut_sop(w_.dut_disp_sop);
  f.dut_eop(w_.dut_disp_eop);
  f.data(w_.disp_data);
  f.invalid(w_.disp_invalid);
  f.valid(w_.disp_valid);
  f.ready(w_.disp_ready);
  f.sop(w_.disp_sop);
  f.eop(w_.disp_eop);
}

void Bench::bindTestbench() {
  connect(left_source_, clk_, w_.reset, w_.left_data, w_.left_valid, w_.left_ready, w_.left_sop, w_.left_eop,
          w_.cfg_width, w_.cfg_height);
  connect(right_source_, clk_, w_.reset, w_.right_data, w_.right_valid, w_.right_ready, w_.right_sop, w_.right_eop,
          w_.right_cfg_width, w_.right_cfg_height);
  sink_.clk(clk_);
  sink_.ready(w_.disp_ready);
  watch(left_monitor_, clk_, w_.reset, w_.left_data, w_.no_flag, w_.left_valid, w_.left_ready, w_.left_sop,
        w_.left_eop);
  watch(right_monitor_, clk_, w_.reset, w_.right_data, w_.no_flag, w_.right_valid, w_.right_ready, w_.right_sop,
        w_.right_eop);
  watch(disp_monitor_, clk_, w_.reset, w_.disp_data, w_.disp_invalid, w_.disp_valid, w_.disp_ready, w_.disp_sop,
        w_.disp_eop);
}

void Bench::openTrace() {
  if (options_.vcd_path.empty()) return;
  std::string base = options_.vcd_path;
  if (base.size() > 4 && base.compare(base.size() - 4, 4, ".vcd") == 0) base.resize(base.size() - 4);
  vcd_ = sc_core::sc_create_vcd_trace_file(base.c_str());
  vcd_->set_time_unit(1.0, sc_core::SC_NS);
  if (options_.model != Model::kHdl) dut_.trace(vcd_);
  if (hdl_) hdl_->trace(vcd_);
}

void Bench::advance(long long cycles) {
  sc_core::sc_start(static_cast<double>(cycles) * period_);
  cycle_ += cycles;
}

// Tracing stops after `limit` cycles (0 = never).
void Bench::stopTraceAt(long long limit) {
  if (vcd_ != nullptr && limit > 0 && cycle_ >= limit) {
    sc_core::sc_close_vcd_trace_file(vcd_);
    vcd_ = nullptr;
  }
}

// Reset mid-run: every frame whose output is not complete is lost; the sources restart together at the first
// frame neither had begun, and the monitors expect that frame next.
void Bench::resetMidRun() {
  const std::size_t resume = std::max(left_source_.nextWholeFrame(), right_source_.nextWholeFrame());
  for (std::size_t f = disp_monitor_.frame(); f < std::min(resume, frames_.size()); ++f)
    scoreboard_.abandon(static_cast<int>(f));
  left_source_.restartAt(resume);
  right_source_.restartAt(resume);
  left_monitor_.resyncTo(resume);
  right_monitor_.resyncTo(resume);
  disp_monitor_.resyncTo(resume);
  w_.reset.write(true);
  advance(options_.reset_cycles);
  w_.reset.write(false);
  last_activity_ = cycle_;
}

bool Bench::run(long long watchdog) {
  const auto t0 = std::chrono::steady_clock::now();
  auto last_progress = t0;
  w_.reset.write(true);
  advance(kInitialResetCycles);
  w_.reset.write(false);
  const long long chunk = std::min(kMaxStepCycles, std::max(kMinStepCycles, watchdog / 4));
  bool reset_done = options_.reset_at_cycle < 0;
  bool watchdog_fired = false;
  while (!scoreboard_.complete()) {
    if (!reset_done && cycle_ >= options_.reset_at_cycle) {
      reset_done = true;
      resetMidRun();
      continue;
    }
    long long step = chunk;
    if (!reset_done) step = std::min(step, std::max(1LL, options_.reset_at_cycle - cycle_));
    if (vcd_ != nullptr && options_.vcd_cycles > 0) step = std::min(step, std::max(1LL, options_.vcd_cycles - cycle_));
    advance(step);
    stopTraceAt(options_.vcd_cycles);
    if (hdl_ && hdl_->diverged()) break;  // lockstep: the first divergence ends the run
    if (!scoreboard_.complete() && cycle_ - last_activity_ > watchdog) {
      watchdog_fired = true;
      watchdog_cycle_ = cycle_;
      break;
    }
    if (options_.progress) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_progress > std::chrono::milliseconds(500)) {
        last_progress = now;
        std::fprintf(stderr, "\rstereo_tb: %lld cycles, %lld / %lld output pixels", cycle_, scoreboard_.received(),
                     scoreboard_.expectedBeats());
      }
    }
  }
  if (!watchdog_fired && !(hdl_ && hdl_->diverged())) advance(2 * rtl::Timing::pipelineLatency(options_.config) + kExtraBeatWindowCycles);
  wall_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (options_.progress) std::fprintf(stderr, "\r%70s\r", "");
  if (vcd_ != nullptr) sc_core::sc_close_vcd_trace_file(vcd_);
  vcd_ = nullptr;
  return !watchdog_fired;
}

FrameTiming Bench::frameTiming(std::size_t f) const {
  FrameTiming t;
  if (scoreboard_.abandoned(static_cast<int>(f))) return t;
  const std::vector<long long>& out = scoreboard_.outputCycles(static_cast<int>(f));
  const std::size_t n = out.size();
  auto pair_cycle = [&](std::size_t k) { return std::max(left_cycles_[f][k], right_cycles_[f][k]); };
  t.first_input = pair_cycle(0);
  t.last_input = pair_cycle(n - 1);
  t.first_output = out.front();
  t.last_output = out.back();
  const std::size_t lag = static_cast<std::size_t>(rtl::Timing::windowLag(options_.config, frames_[f].left.cols));
  for (std::size_t j = 0; j + lag < n; ++j) {
    if (out[j] < 0 || pair_cycle(j + lag) < 0) continue;
    const long long l = out[j] - pair_cycle(j + lag);
    t.latency_min = t.latency_min < 0 ? l : std::min(t.latency_min, l);
    t.latency_max = std::max(t.latency_max, l);
  }
  return t;
}

void Bench::collect(SimResult& result) {
  result.simulated_cycles = static_cast<long long>(sc_core::sc_time_stamp() / period_);
  result.wall_seconds = wall_seconds_;
  result.watchdog_cycle = watchdog_cycle_;
  result.last_activity_cycle = last_activity_;
  result.golden_mismatches = scoreboard_.valueMismatches();
  result.validity_mismatches = scoreboard_.validityMismatches();
  result.dirty_invalid_beats = scoreboard_.dirtyInvalidBeats();
  result.first_dirty_invalid_cycle = scoreboard_.firstDirtyInvalidCycle();
  result.compared_pixels = scoreboard_.received();
  result.missing_pixels = scoreboard_.expectedBeats() - scoreboard_.received();
  result.first_mismatches = scoreboard_.firstMismatches();
  result.dut_error = w_.status_error.read();
  result.dut_error_code = w_.status_code.read();
  result.footprint = dut_.footprint();
  if (injector_) result.fault_cycle = injector_->faultCycle();
  result.model = options_.model;
  if (hdl_) {
    result.lockstep = hdl_->lockstep();
    result.hdl_widths = hdl_->widths();
    result.hdl_build_seconds = hdl_->plugin().buildSeconds();
  }
  for (std::size_t f = 0; f < frames_.size(); ++f) {
    result.outputs.push_back(scoreboard_.output(static_cast<int>(f)));
    result.abandoned.push_back(scoreboard_.abandoned(static_cast<int>(f)));
    result.timing.push_back(frameTiming(f));
  }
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
  return static_cast<int>(std::count(abandoned.begin(), abandoned.end(), true));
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

std::string SimResult::failureReason() const {
  std::vector<std::string> parts;
  auto first = [&](bool validity) -> std::string {
    for (const Mismatch& m : first_mismatches) {
      if (((m.expected < 0) != (m.got < 0)) != validity) continue;
      auto text = [](int d) { return d < 0 ? std::string("invalid") : std::to_string(d); };
      return " (first: frame " + std::to_string(m.frame) + " pixel (" + std::to_string(m.x) + ", " +
             std::to_string(m.y) + ") at cycle " + std::to_string(m.cycle) + ": expected " + text(m.expected) +
             ", got " + text(m.got) + ")";
    }
    return "";
  };
  if (golden_mismatches > 0)
    parts.push_back("scoreboard: " + std::to_string(golden_mismatches) + " wrong value(s)" + first(false));
  if (validity_mismatches > 0)
    parts.push_back("scoreboard: " + std::to_string(validity_mismatches) + " wrong validity" + first(true));
  if (dirty_invalid_beats > 0)
    parts.push_back("scoreboard: " + std::to_string(dirty_invalid_beats) + " invalid beat(s) with disp_data not 0 (first at cycle " +
                    std::to_string(first_dirty_invalid_cycle) + ")");
  if (missing_pixels > 0)
    parts.push_back("scoreboard: " + std::to_string(missing_pixels) + " expected pixel(s) never came out");
  if (!violations.empty())
    parts.push_back(std::to_string(violations.size()) + " protocol violation(s) (first: cycle " +
                    std::to_string(violations.front().cycle) + " " + violations.front().interface_name + ": " +
                    violations.front().rule + ")");
  if (watchdog_fired)
    parts.push_back("watchdog: no beat moved on any interface from cycle " + std::to_string(last_activity_cycle) +
                    " to cycle " + std::to_string(watchdog_cycle));
  if (dut_error) parts.push_back("DUT status_error, code " + std::to_string(dut_error_code));
  if (lockstep.first) parts.push_back("lockstep: the SystemC model and the HDL diverge at " + lockstep.first->describe());
  if (compared_pixels == 0) parts.push_back("no output pixel compared");
  if (firstCompleteFrame() >= outputs.size()) parts.push_back("no frame came out whole");
  std::string reason;
  for (const std::string& p : parts) reason += (reason.empty() ? "" : "; ") + p;
  return reason;
}

SimResult runSimulation(const SimOptions& options, const std::vector<Frame>& frames) {
  checkFrames(options.config, frames);
  int max_width = 0;
  for (const Frame& f : frames) max_width = std::max(max_width, f.left.cols);
  SimResult result;
  Bench bench(options, frames, result.violations);
  result.watchdog_fired = !bench.run(watchdogLimit(options, max_width));
  bench.collect(result);
  return result;
}

}  // namespace tb
