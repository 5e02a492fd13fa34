#include "prefilter_xsobel.hpp"

#include <algorithm>

namespace rtl {

namespace {
// The line buffer as three lanes, one memory each: a lane is written by its input row while the other two are
// read, so every slot reads and writes without port conflicts.
constexpr int kLanes = 3;
int lane(long long row) { return static_cast<int>(row % kLanes); }
}  // namespace

PrefilterXSobel::PrefilterXSobel(sc_core::sc_module_name name, const stereo::PipelineConfig& config)
    : ClockedBlock(name, clk), config_(config), cap_(config.bm.prefilter_cap) {
  for (int l = 0; l < kLanes; ++l) lanes_.emplace_back(config.max_width, 1);
}

MemoryFootprint PrefilterXSobel::footprint() const {
  MemoryFootprint f;
  for (int l = 0; l < kLanes; ++l) f += packIntoM4k(config_.max_width, 8);
  return f;
}

void PrefilterXSobel::trace(sc_core::sc_trace_file* tf) const {
  const std::string p = name();
  sc_core::sc_trace(tf, flush_remaining_, p + ".flush_remaining");
  sc_core::sc_trace(tf, fifo_.count(), p + ".fifo_count");
}

void PrefilterXSobel::clear() {
  in_frame_ = out_frame_ = pending_frame_ = false;
  in_ = out_ = pending_ = FrameSize{};
  in_x_ = in_y_ = 0;
  row_count_ = 0;
  out_index_ = 0;
  flush_remaining_ = 0;
  stage1_ = Step{};
  fifo_.clear();
  error_ = false;
}

std::uint8_t PrefilterXSobel::sobel() const {
  const auto& w = window_;
  const int v = (w[2][0] - w[0][0]) + 2 * (w[2][1] - w[0][1]) + (w[2][2] - w[0][2]);
  return static_cast<std::uint8_t>(std::clamp(v, -cap_, cap_) + cap_);
}

void PrefilterXSobel::issueOutput(Step& s, bool cap) {
  const long long total = static_cast<long long>(out_.width) * out_.height;
  const int x = static_cast<int>(out_index_ % out_.width);
  const int y = static_cast<int>(out_index_ / out_.width);
  s.output = true;
  s.out_cap = cap || x == 0 || x == out_.width - 1 || (y == out_.height - 1 && out_.height % 2 == 1);
  s.out.sop = out_index_ == 0;
  s.out.eop = out_index_ == total - 1;
  s.out.width = static_cast<std::uint16_t>(out_.width);
  s.out.height = static_cast<std::uint16_t>(out_.height);
  if (++out_index_ == total) {  // the output frame is complete: the frame received behind it takes over
    out_frame_ = pending_frame_;
    out_ = pending_;
    pending_frame_ = false;
    out_index_ = 0;
  }
}

void PrefilterXSobel::tick() {
  if (reset.read()) {
    clear();
    in.ready.write(false);
    out.valid.write(false);
    status_error.write(false);
    return;
  }
  if (out.valid.read() && out.ready.read()) fifo_.pop();  // the consumer took the head
  completeWindow();
  // Stage 1: this edge's slot — an arriving pixel, one output, or both.
  Step s;
  const bool flushing = flush_remaining_ > 0;
  // The flush's last output (the corner, virtual row H + 1) reads nothing: its slot leaves the window to the
  // arriving pixel, the first of the next frame's second row.
  const bool flush_reads = flushing && (out_index_ + out_.width + 1) / out_.width == out_.height;
  if (in.valid.read() && in.ready.read()) acceptInput(s, flush_reads);
  if (flushing) flushOutput(s);
  stage1_ = s;
  drivePorts();
}

void PrefilterXSobel::completeWindow() {
  // Stage 2: the words read at the previous edge complete the window column; the Sobel register feeds the FIFO.
  if (stage1_.shift) {
    auto word = [&](int l) { return l < 0 ? static_cast<int>(stage1_.px) : static_cast<int>(lanes_[l].q()[0]); };
    window_[0] = window_[1];
    window_[1] = window_[2];
    window_[2] = stage1_.reflect ? std::array<int, 3>{word(stage1_.lane_top), word(stage1_.lane_mid),
                                                      word(stage1_.lane_top)}
                                 : std::array<int, 3>{word(stage1_.lane_top), word(stage1_.lane_mid),
                                                      static_cast<int>(stage1_.px)};
  }
  if (stage1_.output) {
    OutPixel o = stage1_.out;
    o.value = stage1_.out_cap ? static_cast<std::uint8_t>(cap_) : sobel();
    fifo_.push(o);
  }
}

void PrefilterXSobel::startFrame() {
  if (in_frame_) error_ = true;  // the frame before was cut short; this one starts afresh
  in_ = FrameSize{in_cfg_width.read(), in_cfg_height.read(), row_count_};
  in_x_ = in_y_ = 0;
  // A size the line buffers or the definition cannot take: the frame is dropped (and flagged).
  in_frame_ = in_.width >= config_.sad.minWidth() && in_.width <= config_.max_width &&
              in_.height >= config_.sad.minHeight() && in_.height <= stereo::Limits::kMaxHeight;
  if (!in_frame_) {
    error_ = true;
    return;
  }
  if (!out_frame_) {
    out_frame_ = true;
    out_ = in_;
    out_index_ = 0;
  } else {
    pending_frame_ = true;
    pending_ = in_;
  }
}

void PrefilterXSobel::acceptInput(Step& s, bool flush_reads) {
  if (in.sop.read()) startFrame();
  if (!in_frame_) {
    error_ = true;  // a beat outside a frame: dropped
    return;
  }
  const bool last = in_x_ == in_.width - 1 && in_y_ == in_.height - 1;
  if (in.eop.read() != last) error_ = true;  // endofpacket missing at the last pixel, or elsewhere
  const std::uint8_t px = in.data.read();
  const int column = in_x_;
  lanes_[lane(row_count_)].write(column, &px);
  const long long k = static_cast<long long>(in_y_) * in_.width + in_x_;
  if (!flush_reads) {
    // The column x of rows y-2, y-1 (reflect-101 at the top: row -1 is the arriving row 1) and y.
    s.shift = true;
    s.px = px;
    s.lane_top = in_y_ >= 2 ? lane(row_count_ + kLanes - 2) : -1;
    s.lane_mid = in_y_ >= 1 ? lane(row_count_ + kLanes - 1) : -1;
    for (int l : {s.lane_top, s.lane_mid})
      if (l >= 0) lanes_[l].read(column);
    if (k >= in_.width + 1) issueOutput(s, false);
  }
  if (++in_x_ == in_.width) {
    in_x_ = 0;
    ++in_y_;
    ++row_count_;
  }
  if (in_y_ == in_.height) {  // the frame's last pixel: W + 1 outputs remain, the last row read back
    in_frame_ = false;
    flush_remaining_ = in_.width + 1;
  }
}

void PrefilterXSobel::flushOutput(Step& s) {
  // A flush output waits with the input while the FIFO has no room for both: the next frame's first row enters
  // beside the flush instead of after it (which would idle the consumer for a row). Alone it needs one place.
  const long long next_in = in_frame_ ? static_cast<long long>(in_y_) * in_.width + in_x_ : 0;
  const bool input_may_join = !in_frame_ || next_in < in_.width || (next_in == in_.width && flush_remaining_ == 1);
  if (!(!fifo_.full() && (in.ready.read() || !input_may_join))) return;
  // Virtual input k = index + W + 1 of rows H and H + 1: row H reflects to rows H-2, H-1, H-2.
  const long long kv = out_index_ + out_.width + 1;
  const int column = static_cast<int>(kv % out_.width);
  if (kv / out_.width == out_.height) {
    s.shift = true;
    s.reflect = true;
    s.lane_top = lane(out_.base + out_.height - 2);
    s.lane_mid = lane(out_.base + out_.height - 1);
    lanes_[s.lane_top].read(column);
    lanes_[s.lane_mid].read(column);
  }
  issueOutput(s, false);
  --flush_remaining_;
}

void PrefilterXSobel::drivePorts() {
  // Ready for the next edge: room for its output behind the one in stage 1, and while a flush runs only pixels of
  // the next frame's first row (they produce no output and their lane holds no row the flush reads), plus the
  // first pixel of its second row beside the flush's last output.
  const int in_flight = fifo_.count() + (stage1_.output ? 1 : 0);
  const long long next_k = in_frame_ ? static_cast<long long>(in_y_) * in_.width + in_x_ : 0;
  const bool flush_next = flush_remaining_ > 0;
  const bool ready = in_flight + 1 < kFifoDepth &&
                     (!flush_next || !in_frame_ || next_k < in_.width || (next_k == in_.width && flush_remaining_ == 1));
  loadOnChange(in.ready, ready);

  const bool valid = !fifo_.empty();
  loadOnChange(out.valid, valid);
  if (valid) {
    const OutPixel& o = fifo_.front();
    out.data.write(o.value);
    loadOnChange(out.sop, o.sop);
    loadOnChange(out.eop, o.eop);
    loadOnChange(out_cfg_width, o.width);
    loadOnChange(out_cfg_height, o.height);
  }
  loadOnChange(status_error, error_);
}

}  // namespace rtl

namespace rtl {

Resources PrefilterXSobel::estimate() const {
  const int out_bits = config_.bmConfig().prefilteredBits();
  const int size_bits = stereo::bitsFor(static_cast<std::uint32_t>(stereo::Limits::kMaxLineWidth));
  const int column_bits = stereo::bitsFor(static_cast<std::uint32_t>(config_.max_width - 1));
  Resources r;
  for (int l = 0; l < kLanes; ++l) r += cost::memory(config_.max_width, 8);
  r += cost::registerBits(9LL * 8 + 8);  // the 3 x 3 window and the arriving pixel's stage register
  // Sobel: three column differences (9 bits), the middle one doubled (a shift), two additions (11 bits).
  r += cost::adder(9, false) * 3 + cost::adder(10, false) + cost::adder(11, false);
  r += cost::comparator(11) * 2 + cost::mux(3, out_bits, true);  // clip to [-cap, cap], + cap, registered
  // Output FIFO: value, sop, eop and the frame size per entry, and its read select.
  const int entry = 8 + 2 + 2 * size_bits;
  r += cost::registerBits(static_cast<long long>(kFifoDepth) * entry) + cost::mux(kFifoDepth, entry, true);
  // Input column and row, output index, flush count, row count mod 3; frame sizes in and out.
  r += cost::counter(column_bits) * 2 + cost::counter(2 * size_bits) + cost::counter(size_bits) + cost::counter(2);
  r += cost::registerBits(4LL * size_bits);
  r += cost::glue(cost::kControlAllowanceLuts);  // slot decisions, ready, border and reflection selects
  return r;
}

}  // namespace rtl
