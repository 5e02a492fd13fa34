#include "testbench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>
#include <stdexcept>
#include <string>

#include "disparity_sink.hpp"
#include "dut_wires.hpp"
#include "edge_clock.hpp"
#include "fault_injector.hpp"
#include "pixel_source.hpp"
#include "stereo/errors.hpp"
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

// Mismatches listed in SimResult::first_mismatches.
constexpr std::size_t kKeptMismatches = 10;

// Every signal between the testbench and the DUT (dut_wires.hpp).
using Wires = DutWires;
using Bool = Wire<bool>;
using Clock = sc_core::sc_signal_in_if<bool>;

// The testbench's clocked blocks (the sources, the monitors, the sink when it stalls) run from this one process, in
// a fixed order, instead of one process each (see rtl::ClockedBlock): they talk to each other and to the DUT only
// through signals, so the order does not change what any of them sees. Held by their own (final) types, so each
// tick() is a direct call. A ClockedBlock itself: its own process on clk, or the clock's in direct mode
// (EdgeClock::tickDirectly).
class TestbenchProcess final : public rtl::ClockedBlock {
 public:
  sc_core::sc_in<bool> clk{"clk"};

  // `sink` only when it stalls (without stalls it holds ready high and has nothing to do at an edge).
  TestbenchProcess(const sc_core::sc_module_name& name, PixelSource& left_source, PixelSource& right_source,
                   StreamMonitor<std::uint8_t>& left_monitor, StreamMonitor<std::uint8_t>& right_monitor,
                   StreamMonitor<std::uint16_t>& disp_monitor, DisparitySink* sink, VectorRecorder* vectors)
      : ClockedBlock(name, clk),
        left_source_(left_source),
        right_source_(right_source),
        left_monitor_(left_monitor),
        right_monitor_(right_monitor),
        disp_monitor_(disp_monitor),
        sink_(sink),
        vectors_(vectors) {
    left_source_.clockedByParent();
    right_source_.clockedByParent();
    left_monitor_.clockedByParent();
    right_monitor_.clockedByParent();
    disp_monitor_.clockedByParent();
    if (sink_ != nullptr) sink_->clockedByParent();
  }

  void tick() override {
    if (vectors_ != nullptr) vectors_->sample();  // before any block of this edge writes
    left_source_.tick();
    right_source_.tick();
    left_monitor_.tick();
    right_monitor_.tick();
    disp_monitor_.tick();
    if (sink_ != nullptr) sink_->tick();
  }

 private:
  PixelSource& left_source_;
  PixelSource& right_source_;
  StreamMonitor<std::uint8_t>& left_monitor_;
  StreamMonitor<std::uint8_t>& right_monitor_;
  StreamMonitor<std::uint16_t>& disp_monitor_;
  DisparitySink* sink_;
  VectorRecorder* vectors_;
};

// A source drives one pixel interface (and, on the left, the frame size).
void connect(PixelSource& source, Clock& clk, Bool& reset, StreamWires<std::uint8_t>& pixels,
             Wire<std::uint16_t>& cfg_width, Wire<std::uint16_t>& cfg_height) {
  source.clk(clk);
  source.reset(reset);
  source.out.bind(pixels);
  source.cfg_width(cfg_width);
  source.cfg_height(cfg_height);
}

// A monitor watches one interface: its handshake, framing and payload (data and flag).
template <typename Data, typename Stream>
void watch(StreamMonitor<Data>& monitor, Clock& clk, Bool& reset, Stream& stream, Bool& flag) {
  monitor.clk(clk);
  monitor.reset(reset);
  monitor.stream.bind(stream);
  monitor.flag(flag);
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

std::vector<long long> beatsPerFrame(const FrameSequence& frames) {
  std::vector<long long> beats;
  for (std::size_t f = 0; f < frames.count(); ++f) beats.push_back(static_cast<long long>(frames.frameSize(f).area()));
  return beats;
}

// A frame while the run holds it: the images, its checks and the cycle of each of its input pixels.
struct LiveFrame {
  std::size_t index = 0;
  Frame frame;
  std::vector<stereo::DisparityMap> expected;  // the frame's expected map alone (its scoreboard refers to it)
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
  std::size_t peakHeld() const { return peak_; }
  bool holds(std::size_t f) const { return f >= first_ && f < end(); }
  LiveFrame& at(std::size_t f) { return *live_[f - first_]; }
  const LiveFrame& at(std::size_t f) const { return *live_[f - first_]; }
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
  long long pixelsOf(std::size_t f) const { return static_cast<long long>(at(f).frame.left.total()); }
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

// The live frame a monitor's beats belong to, looked up in the window only when the monitor moves on to another
// frame (a beat per cycle would otherwise pay for a lookup each). A frame leaves the window only after its last
// beat on every interface (or after a reset, when the monitors move past it), so the kept frame is still held.
class FrameCursor {
 public:
  explicit FrameCursor(FrameWindow& window) : window_(window) {}
  LiveFrame& at(std::size_t f) {
    if (live_ == nullptr || f != frame_) {
      live_ = &window_.at(f);
      frame_ = f;
    }
    return *live_;
  }

 private:
  FrameWindow& window_;
  std::size_t frame_ = 0;
  LiveFrame* live_ = nullptr;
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

// The rising-edge-only clock serves when no waveform is traced and only SystemC processes watch the clock (a
// Verilated model evaluates on the clock's level changes, so --model hdl and lockstep keep sc_clock).
bool edgeClockWillDo(const SimOptions& options) {
  return options.vcd_path.empty() && options.model == Model::kSystemC;
}

// With the rising-edge-only clock and no fault injector (whose processes wait for the edge), the clock ticks the
// testbench's blocks and the DUT itself (EdgeClock's direct mode): one process and one delta per cycle.
bool directClockWillDo(const SimOptions& options) {
  return edgeClockWillDo(options) && options.output_fault.kind == OutputFault::Kind::kNone &&
         options.input_fault.kind == StreamFault::Kind::kNone;
}

// The elaborated testbench: clock, wires, DUT, sources, sink, the three monitors and the frames it holds (each with
// its scoreboard and the cycle of every input beat, for the latency figures), and the cycle of the last beat on any
// interface (for the watchdog).
class Bench {
 public:
  Bench(const SimOptions& options, FrameSequence& frames, const FrameCallback& on_frame, SimResult& result)
      : options_(options),
        frames_(frames),
        on_frame_(on_frame),
        result_(result),
        period_(1000.0 / options.clock_mhz, sc_core::SC_NS),
        beats_(beatsPerFrame(frames)),
        window_(frames),
        left_frames_(window_, true),
        right_frames_(window_, false),
        // Without a waveform to show the clock, a clock of rising edges only saves a time step per cycle.
        edge_clock_(edgeClockWillDo(options) ? std::make_unique<EdgeClock>("clk", period_) : nullptr),
        traced_clock_(edgeClockWillDo(options) ? nullptr
                                               : std::make_unique<sc_core::sc_clock>("clk", period_, 0.5,
                                                                                     sc_core::SC_ZERO_TIME, true)),
        clk_(edge_clock_ ? static_cast<Clock&>(*edge_clock_) : static_cast<Clock&>(*traced_clock_)),
        dut_("dut", options.config),
        left_source_("left_source", left_frames_, options.input_gap_probability, options.seed * 2 + 1),
        right_source_("right_source", right_frames_, options.input_gap_probability, options.seed * 2 + 2),
        sink_("sink", options.output_stall_probability, options.seed * 2 + 3),
        left_monitor_("left_monitor", beats_, period_, inputRecorder(true), result.violations),
        right_monitor_("right_monitor", beats_, period_, inputRecorder(false), result.violations),
        disp_monitor_(
            "disp_monitor", beats_, period_,
            [this, frames = FrameCursor(window_)](long long cycle, int f, long long i, std::uint16_t data,
                                                  bool invalid) mutable {
              LiveFrame& live = frames.at(static_cast<std::size_t>(f));
              live.scoreboard->onOutput(cycle, 0, i, data, invalid);
              if (options_.vectors != nullptr) options_.vectors->beat(f, i, live.frame.expected);
              last_activity_ = cycle;
            },
            result.violations),
        tb_process_("tb_process", left_source_, right_source_, left_monitor_, right_monitor_, disp_monitor_,
                    sink_.stalls() ? &sink_ : nullptr, options.vectors) {
    if (options.vectors != nullptr) options.vectors->bind(w_);
    clockTestbench();
    if (options.output_fault.kind != OutputFault::Kind::kNone)
      injector_ = std::make_unique<FaultInjector<std::uint16_t>>("fault_injector", options.output_fault, period_);
    makeInputInjector();
    for (long long n : beats_) expected_beats_ += n;
    bindDut();
    bindTestbench();
    checkTraceSelection();
    updateTrace();
  }

  // Runs until every expected beat has come out or the watchdog fires, then long enough for an extra beat to
  // show; false when the watchdog fired.
  bool run(long long watchdog);
  void collect();

 private:
  StreamMonitor<std::uint8_t>::BeatCallback inputRecorder(bool left);
  void makeInputInjector();
  // In direct mode (directClockWillDo) the clock ticks tb_process_'s blocks and the DUT itself.
  void clockTestbench();
  // Reset, written between two sc_start calls (EdgeClock::deferNextEdge).
  void driveReset(bool on);
  void bindDut();
  void bindTestbench();
  // The waveform window (SimOptions::vcd_*): the selection is checked at elaboration; the trace file opens at
  // vcd_start (SystemC takes no signal into a trace file after its first time step, so a file opened mid-run is
  // a new one) and closes after vcd_cycles. advance() stops at both boundaries.
  void checkTraceSelection();
  void openTrace();
  void closeTrace();
  void updateTrace();
  long long nextTraceBoundary() const;
  void advance(long long cycles);
  void resetMidRun();
  // The frames the sources may reach within `cycles` cycles are loaded.
  void loadAhead(long long cycles);
  // Hands over (and drops) the frames whose every expected beat has been checked, oldest first.
  void handOverChecked();
  void handOver(LiveFrame& live);
  bool allChecked() const { return result_.timing.size() == frames_.count(); }
  long long received() const;
  FrameTiming frameTiming(const LiveFrame& live) const;

  const SimOptions& options_;
  FrameSequence& frames_;
  const FrameCallback& on_frame_;
  SimResult& result_;
  const sc_core::sc_time period_;
  const std::vector<long long> beats_;
  long long expected_beats_ = 0;
  long long checked_beats_ = 0;  // beats of the frames handed over
  FrameWindow window_;
  SideView left_frames_, right_frames_;
  long long last_activity_ = 0;
  long long cycle_ = 0;
  long long watchdog_cycle_ = -1;
  double wall_seconds_ = 0.0;

  std::unique_ptr<EdgeClock> edge_clock_;
  std::unique_ptr<sc_core::sc_clock> traced_clock_;  // when a waveform is traced
  Clock& clk_;
  Wires w_;
  rtl::StereoTop dut_;
  PixelSource left_source_, right_source_;
  DisparitySink sink_;
  StreamMonitor<std::uint8_t> left_monitor_, right_monitor_;
  StreamMonitor<std::uint16_t> disp_monitor_;
  TestbenchProcess tb_process_;
  std::unique_ptr<FaultInjector<std::uint16_t>> injector_;  // test-only, see SimOptions::output_fault
  // Test-only, see SimOptions::input_fault: the injector on one input and the wires from its source.
  std::unique_ptr<FaultInjector<std::uint8_t>> input_injector_;
  std::unique_ptr<PixelSourceWires> source_wires_;
  // --model hdl/lockstep (hdl_cosim.hpp): the Verilated stereo_top; its outputs in lockstep (or the parked SystemC
  // model's with --model hdl) go to shadow_; parked_clk_ never ticks.
  Wires shadow_{"shadow_"};
  sc_core::sc_signal<bool> parked_clk_{"parked_clk"};
  std::unique_ptr<HdlCoSim> hdl_;
  sc_core::sc_trace_file* vcd_ = nullptr;
  // Between the DUT's trace() and SystemC's file; kept for the run since SystemC registers ports' traces at the
  // end of elaboration through the file they were given.
  std::unique_ptr<SelectingTraceFile> dry_trace_, selecting_trace_;
  bool trace_done_ = false;  // the window was traced (or the run is past it)
};

}  // namespace

long long watchdogLimit(const SimOptions& options, int max_width) {
  if (options.watchdog_cycles > 0) return options.watchdog_cycles;
  // The longest silence a correct run can show is the first output's wait, about D / P slots for each of r + 1
  // lines plus the pipeline, stretched by gaps and stalls.
  const double slowdown = 1.0 / std::max(kWatchdogMinPassRate, 1.0 - options.input_gap_probability) /
                          std::max(kWatchdogMinPassRate, 1.0 - options.output_stall_probability);
  const stereo::PipelineConfig& c = options.config;
  // The matching stages lag further: census c / 2 rows and columns, the check D - 1 and the median W + 1 pixels.
  const double matching_lag = static_cast<double>(c.sad.censusRadius()) * (max_width + 1) +
                              c.checkLag() +
                              (c.sad.medianFilter() ? max_width + 1 : 0);
  const double first_output_wait =
      static_cast<double>(c.sweeps()) * ((c.sad.radius() + 2) * static_cast<double>(max_width) + matching_lag) +
      static_cast<double>(rtl::Timing::pipelineLatency(c));
  return static_cast<long long>(slowdown * kWatchdogMargin * first_output_wait) + kWatchdogSlackCycles;
}

namespace {

StreamMonitor<std::uint8_t>::BeatCallback Bench::inputRecorder(bool left) {
  return [this, left, frames = FrameCursor(window_)](long long cycle, int f, long long i, std::uint8_t,
                                                     bool) mutable {
    LiveFrame& live = frames.at(static_cast<std::size_t>(f));
    (left ? live.left_cycles : live.right_cycles)[static_cast<std::size_t>(i)] = cycle;
    last_activity_ = cycle;
  };
}

void Bench::makeInputInjector() {
  const InputFault& fault = options_.input_fault;
  if (fault.kind == StreamFault::Kind::kNone) return;
  if (injector_) throw std::logic_error("SimOptions::output_fault and input_fault: one fault per run");
  if (fault.kind == StreamFault::Kind::kFlipValidity || fault.kind == StreamFault::Kind::kDirtyInvalidBeat)
    throw std::logic_error("SimOptions::input_fault: the pixel inputs carry no validity flag");
  source_wires_ = std::make_unique<PixelSourceWires>();
  input_injector_ = std::make_unique<FaultInjector<std::uint8_t>>(
      fault.side == InputFault::Side::kLeft ? "left_fault_injector" : "right_fault_injector",
      StreamFault{fault.kind, fault.at_cycle}, period_);
}

void Bench::clockTestbench() {
  if (!directClockWillDo(options_)) return;
  tb_process_.clockedByParent();
  dut_.clockedByParent();
  edge_clock_->tickDirectly({&tb_process_, &dut_});
}

void Bench::driveReset(bool on) {
  w_.reset.write(on);
  if (edge_clock_) edge_clock_->deferNextEdge();
}

void Bench::bindDut() {
  if (options_.model != Model::kSystemC) {
    // --model hdl: the Verilated stereo_top drives the testbench; the SystemC model stays elaborated (for its
    // resource estimate) on a clock that never ticks. --model lockstep: both run on the same inputs.
    if (injector_ || input_injector_)
      throw std::logic_error("SimOptions::output_fault and input_fault apply to the SystemC model alone");
    const bool lockstep = options_.model == Model::kLockstep;
    if (lockstep) tb::bindDut(dut_, clk_, w_);
    else tb::bindDut(dut_, parked_clk_, shadow_);
    hdl_ = std::make_unique<HdlCoSim>(options_.config, *traced_clock_, w_, lockstep ? shadow_ : w_, lockstep ? &w_ : nullptr,
                                      options_.lockstep_tamper, true);
    return;
  }
  if (!injector_) {
    tb::bindDut(dut_, clk_, w_);
    return;
  }
  // A FaultInjector between the DUT's disparity port and the testbench's.
  tb::bindDut(dut_, clk_, w_, w_.dut_disp);
  FaultInjector<std::uint16_t>& f = *injector_;
  f.clk(clk_);
  f.bindDisparity(w_.dut_disp, w_.disp);
}

void Bench::bindTestbench() {
  const bool left_fault = input_injector_ && options_.input_fault.side == InputFault::Side::kLeft;
  const bool right_fault = input_injector_ && !left_fault;
  connect(left_source_, clk_, w_.reset, left_fault ? source_wires_->pixels : w_.left, w_.cfg_width, w_.cfg_height);
  connect(right_source_, clk_, w_.reset, right_fault ? source_wires_->pixels : w_.right, w_.right_cfg_width,
          w_.right_cfg_height);
  if (input_injector_) {
    // Between the source and the DUT's input; the input monitor watches the DUT's side.
    StreamWires<std::uint8_t>& dut_side = left_fault ? w_.left : w_.right;
    FaultInjector<std::uint8_t>& f = *input_injector_;
    f.clk(clk_);
    f.up.bind(source_wires_->pixels);
    f.up_flag(source_wires_->no_flag);
    f.down.bind(dut_side);
    f.flag(source_wires_->flag_out);
  }
  sink_.clk(clk_);
  sink_.ready(w_.disp.ready);
  tb_process_.clk(clk_);
  watch(left_monitor_, clk_, w_.reset, w_.left, w_.no_flag);
  watch(right_monitor_, clk_, w_.reset, w_.right, w_.no_flag);
  watch(disp_monitor_, clk_, w_.reset, w_.disp, w_.disp.invalid);
}

void Bench::checkTraceSelection() {
  if (options_.vcd_path.empty()) return;
  const TraceSelection& selection = options_.vcd_signals;
  dry_trace_ = std::make_unique<SelectingTraceFile>(nullptr, [](const std::string&) { return true; });
  if (options_.model != Model::kHdl) dut_.trace(dry_trace_.get());
  if (hdl_) hdl_->trace(dry_trace_.get());
  if (selection.kind != TraceSelection::Kind::kList) return;
  std::vector<std::string> blocks;
  for (const std::string& name : dry_trace_->offered()) {
    const std::string block = signalBlock(name);
    if (!block.empty() && std::find(blocks.begin(), blocks.end(), block) == blocks.end()) blocks.push_back(block);
  }
  for (const std::string& name : selection.names) {
    if (std::find(blocks.begin(), blocks.end(), name) != blocks.end()) continue;
    std::string known;
    for (const std::string& b : blocks) known += (known.empty() ? "" : ", ") + b;
    throw stereo::ConfigError("--vcd-signals: this design has no block '" + name + "' (its blocks: " + known + ")");
  }
}

void Bench::openTrace() {
  const std::string base = vcdBase(options_.vcd_path);
  vcd_ = sc_core::sc_create_vcd_trace_file(base.c_str());
  vcd_->set_time_unit(1.0, sc_core::SC_NS);
  const TraceSelection selection = options_.vcd_signals;
  selecting_trace_ = std::make_unique<SelectingTraceFile>(
      vcd_, [selection](const std::string& name) { return selection.includes(name); });
  if (options_.model != Model::kHdl) dut_.trace(selecting_trace_.get());
  if (hdl_) hdl_->trace(selecting_trace_.get());
  result_.vcd_first_cycle = cycle_;
}

void Bench::closeTrace() {
  sc_core::sc_close_vcd_trace_file(vcd_);
  vcd_ = nullptr;
  trace_done_ = true;
  result_.vcd_end_cycle = cycle_;
  const long long first_ns = std::llround(result_.vcd_first_cycle * period_.to_seconds() * 1e9);
  if (first_ns > 0) stampInitialValues(vcdBase(options_.vcd_path) + ".vcd", first_ns);
  // The ports' traces joined at the end of elaboration: the declared list is complete once the trace has run.
  result_.vcd_signals = selecting_trace_->declared();
  result_.gtkw_path = vcdBase(options_.vcd_path) + ".gtkw";
  const long long end_ns = std::llround(result_.vcd_end_cycle * period_.to_seconds() * 1e9);
  writeGtkwaveSave(result_.gtkw_path, vcdBase(options_.vcd_path) + ".vcd", result_.vcd_signals,
                   fsmFilters(vcdBase(options_.vcd_path)), {first_ns, end_ns});
}

void Bench::updateTrace() {
  if (options_.vcd_path.empty() || trace_done_) return;
  if (vcd_ == nullptr && cycle_ >= options_.vcd_start) openTrace();
  if (vcd_ != nullptr && options_.vcd_cycles > 0 && cycle_ >= options_.vcd_start + options_.vcd_cycles) closeTrace();
}

long long Bench::nextTraceBoundary() const {
  if (options_.vcd_path.empty() || trace_done_) return -1;
  if (vcd_ == nullptr) return options_.vcd_start;
  return options_.vcd_cycles > 0 ? options_.vcd_start + options_.vcd_cycles : -1;
}

void Bench::advance(long long cycles) {
  while (cycles > 0) {
    long long step = cycles;
    const long long boundary = nextTraceBoundary();
    if (boundary > cycle_) step = std::min(step, boundary - cycle_);
    // The simulation's wall time is the sc_start calls' alone: loading frames (and their golden maps) and handing
    // finished ones over (the caller's scoring) happen between them.
    const auto t0 = std::chrono::steady_clock::now();
    sc_core::sc_start(static_cast<double>(step) * period_);
    wall_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cycle_ += step;
    cycles -= step;
    updateTrace();
  }
}

// Reset mid-run: every frame whose output is not complete is lost; the sources restart together at the first
// frame neither had begun, and the monitors expect that frame next.
void Bench::resetMidRun() {
  const std::size_t resume = std::max(left_source_.nextWholeFrame(), right_source_.nextWholeFrame());
  for (std::size_t f = disp_monitor_.frame(); f < std::min(resume, frames_.count()); ++f)
    window_.at(f).scoreboard->abandon(0);
  handOverChecked();
  left_source_.restartAt(resume);
  right_source_.restartAt(resume);
  left_monitor_.resyncTo(resume);
  right_monitor_.resyncTo(resume);
  disp_monitor_.resyncTo(resume);
  driveReset(true);
  advance(options_.reset_cycles);
  driveReset(false);
  last_activity_ = cycle_;
}

bool Bench::run(long long watchdog) {
  if (options_.progress) options_.progress->start("simulation", static_cast<double>(expected_beats_), "output pixels");
  driveReset(true);
  advance(kInitialResetCycles);
  driveReset(false);
  const long long chunk = std::min(kMaxStepCycles, std::max(kMinStepCycles, watchdog / 4));
  bool reset_done = options_.reset_at_cycle < 0;
  bool watchdog_fired = false;
  while (!allChecked()) {
    if (!reset_done && cycle_ >= options_.reset_at_cycle) {
      reset_done = true;
      resetMidRun();
      continue;
    }
    long long step = chunk;
    if (!reset_done) step = std::min(step, std::max(1LL, options_.reset_at_cycle - cycle_));
    loadAhead(step);
    advance(step);
    handOverChecked();
    if (hdl_ && hdl_->diverged()) break;  // lockstep: the first divergence ends the run
    if (!allChecked() && cycle_ - last_activity_ > watchdog) {
      watchdog_fired = true;
      watchdog_cycle_ = cycle_;
      break;
    }
    if (options_.progress) options_.progress->update(static_cast<double>(received()));
  }
  if (!watchdog_fired && !(hdl_ && hdl_->diverged())) advance(2 * rtl::Timing::pipelineLatency(options_.config) + kExtraBeatWindowCycles);
  if (options_.progress) options_.progress->finish();
  if (vcd_ != nullptr) closeTrace();
  return !watchdog_fired;
}

void Bench::loadAhead(long long cycles) {
  window_.loadAhead(left_source_.frame(), left_source_.pixel(), cycles);
  window_.loadAhead(right_source_.frame(), right_source_.pixel(), cycles);
}

long long Bench::received() const {
  long long n = checked_beats_;
  for (std::size_t f = result_.timing.size(); window_.holds(f); ++f) n += window_.at(f).scoreboard->received();
  return n;
}

FrameTiming Bench::frameTiming(const LiveFrame& live) const {
  FrameTiming t;
  t.width = live.frame.left.cols;
  t.height = live.frame.left.rows;
  if (live.scoreboard->abandoned(0)) return t;
  const std::vector<long long>& out = live.scoreboard->outputCycles(0);
  const std::size_t n = out.size();
  auto pair_cycle = [&](std::size_t k) { return std::max(live.left_cycles[k], live.right_cycles[k]); };
  t.first_input = pair_cycle(0);
  t.last_input = pair_cycle(n - 1);
  t.first_output = out.front();
  t.last_output = out.back();
  const std::size_t lag = static_cast<std::size_t>(rtl::Timing::windowLag(options_.config, t.width));
  for (std::size_t j = 0; j + lag < n; ++j) {
    if (out[j] < 0 || pair_cycle(j + lag) < 0) continue;
    const long long l = out[j] - pair_cycle(j + lag);
    t.latency_min = t.latency_min < 0 ? l : std::min(t.latency_min, l);
    t.latency_max = std::max(t.latency_max, l);
  }
  return t;
}

// The frame's verdict joins the run's, the caller sees the frame and its output, and the frame is dropped.
void Bench::handOver(LiveFrame& live) {
  const Scoreboard& sb = *live.scoreboard;
  FrameOutcome outcome;
  outcome.index = live.index;
  outcome.frame = &live.frame;
  outcome.output = &sb.output(0);
  outcome.timing = frameTiming(live);
  outcome.abandoned = sb.abandoned(0);
  outcome.compared_pixels = sb.received();
  outcome.value_mismatches = sb.valueMismatches();
  outcome.validity_mismatches = sb.validityMismatches();
  outcome.dirty_invalid_beats = sb.dirtyInvalidBeats();
  SimResult& r = result_;
  r.compared_pixels += sb.received();
  r.golden_mismatches += sb.valueMismatches();
  r.validity_mismatches += sb.validityMismatches();
  r.dirty_invalid_beats += sb.dirtyInvalidBeats();
  if (r.first_dirty_invalid_cycle < 0) r.first_dirty_invalid_cycle = sb.firstDirtyInvalidCycle();
  r.missing_pixels += sb.expectedBeats() - sb.received();
  for (Mismatch m : sb.firstMismatches()) {
    if (r.first_mismatches.size() >= kKeptMismatches) break;
    m.frame = static_cast<int>(live.index);
    r.first_mismatches.push_back(m);
  }
  r.timing.push_back(outcome.timing);
  r.abandoned.push_back(outcome.abandoned);
  checked_beats_ += beats_[live.index];
  on_frame_(outcome);
  window_.dropFront();
}

void Bench::handOverChecked() {
  while (!window_.empty() && window_.front().scoreboard->complete()) handOver(window_.front());
}

void Bench::collect() {
  SimResult& r = result_;
  // A run cut short (the watchdog): the frames still held are handed over as they are; those never loaded count
  // as missing.
  while (!window_.empty()) handOver(window_.front());
  for (std::size_t f = r.timing.size(); f < frames_.count(); ++f) {
    r.missing_pixels += beats_[f];
    FrameTiming t;
    t.width = frames_.frameSize(f).width;
    t.height = frames_.frameSize(f).height;
    r.timing.push_back(t);
    r.abandoned.push_back(false);
  }
  r.peak_frames_held = window_.peakHeld();
  r.simulated_cycles = static_cast<long long>(sc_core::sc_time_stamp() / period_);
  r.wall_seconds = wall_seconds_;
  r.watchdog_cycle = watchdog_cycle_;
  r.last_activity_cycle = last_activity_;
  r.dut_error = w_.status_error.read();
  r.dut_error_code = w_.status_code.read();
  r.footprint = dut_.footprint();
  if (injector_) r.fault_cycle = injector_->faultCycle();
  if (input_injector_) r.fault_cycle = input_injector_->faultCycle();
  r.model = options_.model;
  if (hdl_) {
    r.lockstep = hdl_->lockstep();
    r.hdl_widths = hdl_->widths();
    r.hdl_build_seconds = hdl_->plugin().buildSeconds();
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
  for (const FrameTiming& t : timing)
    if (t.width != timing.front().width || t.height != timing.front().height) return false;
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
  if (firstCompleteFrame() >= timing.size()) parts.push_back("no frame came out whole");
  std::string reason;
  for (const std::string& p : parts) reason += (reason.empty() ? "" : "; ") + p;
  return reason;
}

SimResult runSimulation(const SimOptions& options, const std::vector<Frame>& frames) {
  checkFrames(options.config, frames);
  VectorSequence sequence(frames);
  std::vector<stereo::DisparityMap> outputs;
  SimResult result =
      runSimulation(options, sequence, [&outputs](const FrameOutcome& f) { outputs.push_back(*f.output); });
  // A run cut short hands over no output for the frames it never reached: all-invalid maps stand for them.
  for (std::size_t f = outputs.size(); f < frames.size(); ++f) {
    stereo::DisparityMap none;
    none.frac_bits = frames[f].expected.frac_bits;
    none.value = cv::Mat1s::zeros(frames[f].left.size());
    none.valid = cv::Mat1b::zeros(frames[f].left.size());
    outputs.push_back(none);
  }
  result.outputs = std::move(outputs);
  return result;
}

SimResult runSimulation(const SimOptions& options, FrameSequence& frames, const FrameCallback& on_frame) {
  options.config.validate();
  if (options.vcd_start < 0 || options.vcd_cycles < 0)
    throw stereo::ConfigError("the waveform window needs vcd_start >= 0 and vcd_cycles >= 0");
  // Refused before anything is built (the Verilated plugin included), as bad input rather than an internal error.
  if (options.model != Model::kSystemC &&
      (options.output_fault.kind != OutputFault::Kind::kNone || options.input_fault.kind != OutputFault::Kind::kNone))
    throw stereo::ConfigError(
        "a fault injector needs --model systemc: it sits on the SystemC model's streams, and the Verilated model's "
        "ports are bound without it");
  int max_width = 0;
  for (std::size_t f = 0; f < frames.count(); ++f) {
    const cv::Size size = frames.frameSize(f);
    options.config.validateFrame(size.width, size.height);
    max_width = std::max(max_width, size.width);
  }
  SimResult result;
  Bench bench(options, frames, on_frame, result);
  result.watchdog_fired = !bench.run(watchdogLimit(options, max_width));
  bench.collect();
  return result;
}

}  // namespace tb
