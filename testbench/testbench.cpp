#include "testbench.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <deque>
#include <memory>
#include <string>

#include "disparity_sink.hpp"
#include "edge_clock.hpp"
#include "stereo/errors.hpp"
#include "pixel_source.hpp"
#include "timing.hpp"

namespace tb {

namespace {

// A signal between the testbench and the DUT. Each has one writer by construction (one output port bound to it),
// so the kernel's check of the writing process is skipped (it costs on every write).
template <typename T>
using Wire = sc_core::sc_signal<T, sc_core::SC_UNCHECKED_WRITERS>;

// Every signal between the testbench and the DUT, named as the ports they join.
struct Wires {
  Wire<bool> reset{"reset"};
  Wire<std::uint8_t> left_data{"left_data"}, right_data{"right_data"};
  Wire<bool> left_valid{"left_valid"}, left_ready{"left_ready"}, left_sop{"left_sop"}, left_eop{"left_eop"};
  Wire<bool> right_valid{"right_valid"}, right_ready{"right_ready"}, right_sop{"right_sop"}, right_eop{"right_eop"};
  Wire<std::uint16_t> cfg_width{"cfg_width"}, cfg_height{"cfg_height"};
  Wire<std::uint16_t> right_cfg_width{"right_cfg_width"}, right_cfg_height{"right_cfg_height"};
  Wire<std::uint16_t> disp_data{"disp_data"};
  Wire<bool> disp_invalid{"disp_invalid"}, disp_valid{"disp_valid"}, disp_ready{"disp_ready"}, disp_sop{"disp_sop"},
      disp_eop{"disp_eop"};
  Wire<bool> status_error{"status_error"};
  Wire<std::uint8_t> status_code{"status_code"};
  Wire<bool> no_flag{"no_flag"};
};

using Bool = Wire<bool>;
using Clock = sc_core::sc_signal_in_if<bool>;

// The testbench's clocked blocks (the sources, the sink when it stalls) run from this one process, in a fixed
// order, instead of one process each (see rtl::ClockedBlock).
class TestbenchProcess : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};

  TestbenchProcess(const sc_core::sc_module_name& name, std::vector<rtl::ClockedBlock*> blocks)
      : sc_module(name), blocks_(std::move(blocks)) {
    for (rtl::ClockedBlock* b : blocks_) b->clockedByParent();
    SC_HAS_PROCESS(TestbenchProcess);
    SC_METHOD(tick);
    sensitive << clk.pos();
    dont_initialize();
  }

 private:
  void tick() {
    for (rtl::ClockedBlock* b : blocks_) b->tick();
  }
  std::vector<rtl::ClockedBlock*> blocks_;
};

// A source drives one pixel interface (and, on the left, the frame size).
void connect(PixelSource& source, Clock& clk, Bool& reset, Wire<std::uint8_t>& data, Bool& valid, Bool& ready,
             Bool& sop, Bool& eop, Wire<std::uint16_t>& cfg_width, Wire<std::uint16_t>& cfg_height) {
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
void watch(StreamMonitor<Data>& monitor, Clock& clk, Bool& reset, Wire<Data>& data, Bool& flag, Bool& valid,
           Bool& ready, Bool& sop, Bool& eop) {
  monitor.clk(clk);
  monitor.reset(reset);
  monitor.data(data);
  monitor.flag(flag);
  monitor.valid(valid);
  monitor.ready(ready);
  monitor.sop(sop);
  monitor.eop(eop);
}

constexpr std::size_t kKeptMismatches = 10;  // mismatches listed in SimResult::first_mismatches

// A frame while the run holds it: the images, its checks and the cycle of each of its input pixels.
struct LiveFrame {
  std::size_t index = 0;
  Frame frame;
  std::vector<stereo::DisparityMap> expected;  // the frame's expected map alone (the scoreboard refers to it)
  std::unique_ptr<Scoreboard> scoreboard;
  // Cycle at which each input pixel moved, per side; a pixel pair counts from the later one.
  std::vector<long long> left_cycles, right_cycles;
};

// The frames the run holds: loaded from the sequence a little ahead of the sources, dropped (oldest first) once
// their last output beat has been checked.
class FrameWindow {
 public:
  explicit FrameWindow(FrameSequence& sequence) : sequence_(sequence) {}

  std::size_t count() const { return sequence_.count(); }
  std::size_t held() const { return live_.size(); }
  std::size_t peakHeld() const { return peak_; }
  bool holds(std::size_t f) const { return f >= first_ && f < first_ + live_.size(); }
  LiveFrame& at(std::size_t f) { return *live_[f - first_]; }
  LiveFrame& front() { return *live_.front(); }
  bool empty() const { return live_.empty(); }

  // Loads frames until at least `pixels` of them lie ahead of pixel `index` of frame `frame` (a source's
  // position), or the sequence ends: a source moves at most one pixel per cycle, so it cannot run past the loaded
  // frames within `pixels` cycles.
  void loadAhead(std::size_t frame, long long index, long long pixels) {
    long long ahead = 0;  // loaded pixels from the source's position on
    for (std::size_t f = std::max(frame, first_); f < end(); ++f) ahead += pixelsOf(f);
    if (holds(frame)) ahead -= index;
    while (ahead < pixels && end() < count()) {
      const std::size_t f = end();
      load(f);
      if (f >= frame) ahead += pixelsOf(f) - (f == frame ? index : 0);
    }
  }
  void dropFront() {
    live_.pop_front();
    ++first_;
  }

 private:
  std::size_t end() const { return first_ + live_.size(); }
  long long pixelsOf(std::size_t f) { return static_cast<long long>(at(f).frame.left.total()); }
  void load(std::size_t f) {
    auto live = std::make_unique<LiveFrame>();
    live->index = f;
    live->frame = sequence_.load(f);
    const cv::Size size = sequence_.frameSize(f);
    if (live->frame.left.size() != size || live->frame.right.size() != size ||
        live->frame.expected.value.size() != size)
      throw stereo::InputError("frame " + std::to_string(f) + " is not the size of the sequence's frames (" +
                               std::to_string(size.width) + "x" + std::to_string(size.height) + ")");
    if (!live->frame.left.isContinuous() || !live->frame.right.isContinuous())
      throw stereo::ConfigError("frame " + std::to_string(f) + ": the images must be continuous in memory");
    live->expected.push_back(live->frame.expected);
    live->scoreboard = std::make_unique<Scoreboard>(live->expected);
    live->left_cycles.assign(live->frame.left.total(), -1);
    live->right_cycles.assign(live->frame.left.total(), -1);
    live_.push_back(std::move(live));
    peak_ = std::max(peak_, live_.size());
  }

  FrameSequence& sequence_;
  std::deque<std::unique_ptr<LiveFrame>> live_;
  std::size_t first_ = 0;  // index of live_.front()
  std::size_t peak_ = 0;
};

// One side of the window, as a source reads it.
class SideView : public SourceFrames {
 public:
  SideView(FrameWindow& window, bool left) : window_(window), left_(left) {}
  std::size_t count() const override { return window_.count(); }
  SourceFrame frame(std::size_t i) const override {
    const cv::Mat1b& img = left_ ? window_.at(i).frame.left : window_.at(i).frame.right;
    return {img.ptr<std::uint8_t>(0), img.cols, img.rows};
  }

 private:
  FrameWindow& window_;
  bool left_;
};

// The frames of a vector, for the first runSimulation.
class VectorSequence : public FrameSequence {
 public:
  explicit VectorSequence(const std::vector<Frame>& frames) : frames_(frames) {}
  std::size_t count() const override { return frames_.size(); }
  cv::Size frameSize(std::size_t i) const override { return frames_[i].left.size(); }
  Frame load(std::size_t i) override { return frames_[i]; }

 private:
  const std::vector<Frame>& frames_;
};

// The timing figures of a frame whose outputs are all in.
FrameTiming frameTiming(const LiveFrame& live, const stereo::PipelineConfig& config) {
  FrameTiming t;
  t.width = live.frame.left.cols;
  t.height = live.frame.left.rows;
  const std::vector<long long>& out = live.scoreboard->outputCycles(0);
  const std::size_t n = out.size();
  auto pair_cycle = [&](std::size_t k) { return std::max(live.left_cycles[k], live.right_cycles[k]); };
  t.first_input = pair_cycle(0);
  t.last_input = pair_cycle(n - 1);
  t.first_output = out.front();
  t.last_output = out.back();
  const std::size_t lag = static_cast<std::size_t>(rtl::Timing::windowLag(config, t.width));
  for (std::size_t j = 0; j + lag < n; ++j) {
    if (out[j] < 0 || pair_cycle(j + lag) < 0) continue;
    const long long l = out[j] - pair_cycle(j + lag);
    t.latency_min = t.latency_min < 0 ? l : std::min(t.latency_min, l);
    t.latency_max = std::max(t.latency_max, l);
  }
  return t;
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
  for (const FrameTiming& t : timing)
    if (t.width != timing.front().width || t.height != timing.front().height) return false;
  return true;
}

SimResult runSimulation(const SimOptions& options, const std::vector<Frame>& frames) {
  for (const Frame& f : frames)
    if (f.left.size() != f.right.size() || !f.left.isContinuous() || !f.right.isContinuous())
      throw stereo::ConfigError("left and right frames must have the same size");
  VectorSequence sequence(frames);
  std::vector<stereo::DisparityMap> outputs;
  SimResult result =
      runSimulation(options, sequence, [&outputs](const FrameOutcome& f) { outputs.push_back(*f.output); });
  // A run cut short hands over no output for the frames it never reached: all-invalid maps stand for them.
  for (std::size_t f = outputs.size(); f < frames.size(); ++f) {
    stereo::DisparityMap empty;
    empty.frac_bits = frames[f].expected.frac_bits;
    empty.value = cv::Mat1s::zeros(frames[f].left.size());
    empty.valid = cv::Mat1b::zeros(frames[f].left.size());
    outputs.push_back(empty);
  }
  result.outputs = std::move(outputs);
  return result;
}

SimResult runSimulation(const SimOptions& options, FrameSequence& frames, const FrameCallback& on_frame) {
  const stereo::PipelineConfig& config = options.config;
  config.validate();
  std::vector<long long> beats;
  int max_width = 0;
  for (std::size_t f = 0; f < frames.count(); ++f) {
    const cv::Size size = frames.frameSize(f);
    config.validateFrame(size.width, size.height);
    beats.push_back(static_cast<long long>(size.area()));
    max_width = std::max(max_width, size.width);
  }
  const sc_core::sc_time period(1000.0 / options.clock_mhz, sc_core::SC_NS);

  SimResult result;
  FrameWindow window(frames);
  SideView left_frames(window, true), right_frames(window, false);
  long long checked_beats = 0;  // beats of the frames already handed over
  long long last_activity = 0;

  // Without a waveform to show the clock, a clock of rising edges only (EdgeClock) saves a time step per cycle.
  std::unique_ptr<sc_core::sc_clock> traced_clock;
  std::unique_ptr<EdgeClock> edge_clock;
  if (options.vcd_path.empty())
    edge_clock = std::make_unique<EdgeClock>("clk", period);
  else
    traced_clock = std::make_unique<sc_core::sc_clock>("clk", period, 0.5, sc_core::SC_ZERO_TIME, true);
  Clock& clk = edge_clock ? static_cast<Clock&>(*edge_clock) : static_cast<Clock&>(*traced_clock);
  Wires w;
  rtl::StereoTop dut("dut", config);
  PixelSource left_source("left_source", left_frames, options.input_gap_probability, options.seed * 2 + 1);
  PixelSource right_source("right_source", right_frames, options.input_gap_probability, options.seed * 2 + 2);
  DisparitySink sink("sink", options.output_stall_probability, options.seed * 2 + 3);
  StreamMonitor<std::uint8_t> left_monitor(
      "left_monitor", beats, period,
      [&](long long cycle, int f, long long i, std::uint8_t, bool) {
        window.at(static_cast<std::size_t>(f)).left_cycles[static_cast<std::size_t>(i)] = cycle;
        last_activity = cycle;
      },
      result.violations);
  StreamMonitor<std::uint8_t> right_monitor(
      "right_monitor", beats, period,
      [&](long long cycle, int f, long long i, std::uint8_t, bool) {
        window.at(static_cast<std::size_t>(f)).right_cycles[static_cast<std::size_t>(i)] = cycle;
        last_activity = cycle;
      },
      result.violations);
  StreamMonitor<std::uint16_t> disp_monitor(
      "disp_monitor", beats, period,
      [&](long long cycle, int f, long long i, std::uint16_t data, bool invalid) {
        window.at(static_cast<std::size_t>(f)).scoreboard->onOutput(cycle, 0, i, data, invalid);
        last_activity = cycle;
      },
      result.violations);

  dut.clk(clk);
  dut.reset(w.reset);
  dut.left_data(w.left_data);
  dut.left_valid(w.left_valid);
  dut.left_ready(w.left_ready);
  dut.left_sop(w.left_sop);
  dut.left_eop(w.left_eop);
  dut.right_data(w.right_data);
  dut.right_valid(w.right_valid);
  dut.right_ready(w.right_ready);
  dut.right_sop(w.right_sop);
  dut.right_eop(w.right_eop);
  dut.cfg_width(w.cfg_width);
  dut.cfg_height(w.cfg_height);
  dut.disp_data(w.disp_data);
  dut.disp_invalid(w.disp_invalid);
  dut.disp_valid(w.disp_valid);
  dut.disp_ready(w.disp_ready);
  dut.disp_sop(w.disp_sop);
  dut.disp_eop(w.disp_eop);
  dut.status_error(w.status_error);
  dut.status_code(w.status_code);

  connect(left_source, clk, w.reset, w.left_data, w.left_valid, w.left_ready, w.left_sop, w.left_eop, w.cfg_width,
          w.cfg_height);
  connect(right_source, clk, w.reset, w.right_data, w.right_valid, w.right_ready, w.right_sop, w.right_eop,
          w.right_cfg_width, w.right_cfg_height);
  sink.clk(clk);
  sink.ready(w.disp_ready);
  std::vector<rtl::ClockedBlock*> tb_blocks{&left_source, &right_source};
  if (sink.stalls()) tb_blocks.push_back(&sink);
  TestbenchProcess tb_process("tb_process", tb_blocks);
  tb_process.clk(clk);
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
    dut.trace(vcd);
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

  // A frame is handed over (and dropped) once every beat it owes is checked, or at the end of the run.
  const auto hand_over = [&](LiveFrame& live) {
    const Scoreboard& sb = *live.scoreboard;
    FrameOutcome outcome;
    outcome.index = live.index;
    outcome.frame = &live.frame;
    outcome.output = &sb.output(0);
    outcome.abandoned = sb.abandoned(0);
    outcome.compared_pixels = sb.received();
    outcome.value_mismatches = sb.valueMismatches();
    outcome.validity_mismatches = sb.validityMismatches();
    if (outcome.abandoned) {
      outcome.timing.width = live.frame.left.cols;
      outcome.timing.height = live.frame.left.rows;
    } else {
      outcome.timing = frameTiming(live, config);
    }
    result.compared_pixels += sb.received();
    result.golden_mismatches += sb.valueMismatches();
    result.validity_mismatches += sb.validityMismatches();
    result.missing_pixels += sb.expectedBeats() - sb.received();
    for (Mismatch m : sb.firstMismatches()) {
      if (result.first_mismatches.size() >= kKeptMismatches) break;
      m.frame = static_cast<int>(live.index);
      result.first_mismatches.push_back(m);
    }
    result.timing.push_back(outcome.timing);
    result.abandoned.push_back(outcome.abandoned);
    checked_beats += beats[live.index];
    on_frame(outcome);
    window.dropFront();
  };
  const auto hand_over_checked = [&] {
    while (!window.empty() && window.front().scoreboard->complete()) hand_over(window.front());
  };
  const auto all_checked = [&] { return result.timing.size() == frames.count(); };
  const auto received = [&] {
    long long n = checked_beats;
    for (std::size_t f = result.timing.size(); window.holds(f); ++f) n += window.at(f).scoreboard->received();
    return n;
  };
  long long expected_beats = 0;
  for (long long n : beats) expected_beats += n;
  // Before each step of the run: the frames the sources may reach in `cycles` cycles are loaded.
  const auto load_ahead = [&](long long cycles) {
    window.loadAhead(left_source.frame(), left_source.pixel(), cycles);
    window.loadAhead(right_source.frame(), right_source.pixel(), cycles);
  };

  const auto t0 = std::chrono::steady_clock::now();
  auto last_progress = t0;
  w.reset.write(true);
  sc_core::sc_start(2 * period);  // two cycles of reset
  w.reset.write(false);
  const long long chunk = std::min<long long>(4096, std::max<long long>(64, watchdog / 4));
  long long cycle = 2;
  bool reset_done = options.reset_at_cycle < 0;
  while (!all_checked()) {
    if (!reset_done && cycle >= options.reset_at_cycle) {
      // Reset mid-run: every frame whose output is not complete is lost; the sources restart together at the first
      // frame neither had begun, and the monitors expect that frame next.
      reset_done = true;
      const std::size_t resume = std::max(left_source.nextWholeFrame(), right_source.nextWholeFrame());
      for (std::size_t f = disp_monitor.frame(); f < std::min(resume, frames.count()); ++f)
        window.at(f).scoreboard->abandon(0);
      hand_over_checked();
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
    load_ahead(step);
    sc_core::sc_start(static_cast<double>(step) * period);
    cycle += step;
    hand_over_checked();
    if (vcd != nullptr && options.vcd_cycles > 0 && cycle >= options.vcd_cycles) {
      sc_core::sc_close_vcd_trace_file(vcd);
      vcd = nullptr;
    }
    if (!all_checked() && cycle - last_activity > watchdog) {
      result.watchdog_fired = true;
      break;
    }
    if (options.progress) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_progress > std::chrono::milliseconds(500)) {
        last_progress = now;
        std::fprintf(stderr, "\rstereo_tb: %lld cycles, %lld / %lld output pixels", cycle, received(), expected_beats);
      }
    }
  }
  // Run on long enough for an extra beat to show.
  if (!result.watchdog_fired) {
    sc_core::sc_start(static_cast<double>(2 * rtl::Timing::pipelineLatency(config) + 64) * period);
    cycle += 2 * rtl::Timing::pipelineLatency(config) + 64;
  }
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (options.progress) std::fprintf(stderr, "\r%70s\r", "");
  if (vcd != nullptr) sc_core::sc_close_vcd_trace_file(vcd);
  result.simulated_cycles = static_cast<long long>(sc_core::sc_time_stamp() / period);

  // A run cut short (the watchdog): the frames still held are handed over as they are, those never loaded count
  // as missing.
  while (!window.empty()) hand_over(window.front());
  for (std::size_t f = result.timing.size(); f < frames.count(); ++f) {
    result.missing_pixels += beats[f];
    FrameTiming t;
    t.width = frames.frameSize(f).width;
    t.height = frames.frameSize(f).height;
    result.timing.push_back(t);
    result.abandoned.push_back(false);
  }
  result.peak_frames_held = window.peakHeld();
  result.dut_error = w.status_error.read();
  result.dut_error_code = w.status_code.read();
  result.footprint = dut.footprint();
  return result;
}

}  // namespace tb
