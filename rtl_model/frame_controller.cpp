#include "frame_controller.hpp"

namespace rtl {

FrameController::FrameController(sc_core::sc_module_name name, const stereo::PipelineConfig& config,
                                 int output_fifo_depth)
    : ClockedBlock(name, clk),
      config_(config),
      sweeps_(config.sweeps()),
      radius_(config.sad.margin()),
      delayed_(config.delayedOutput()),
      sgm_(config.sad.sgm()),
      min_sgm_width_(config.sgmMinWidth()),
      output_fifo_depth_(output_fifo_depth) {
}

long long FrameController::extraLag() const {
  return config_.checkLag() + (config_.sad.medianFilter() ? width_ + 1 : 0);
}

void FrameController::trace(sc_core::sc_trace_file* tf) const {
  const std::string p = name();
  sc_core::sc_trace(tf, trace_state_, p + ".state");
  sc_core::sc_trace(tf, x_, p + ".column");
  sc_core::sc_trace(tf, y_, p + ".row");
  sc_core::sc_trace(tf, next_group_, p + ".group");
  sc_core::sc_trace(tf, flush_remaining_, p + ".flush_remaining");
  sc_core::sc_trace(tf, in_flight_, p + ".in_flight");
}

Resources FrameController::estimate() const {
  using stereo::PipelineConfig;
  using namespace cost;
  const int field_bits = 16;  // cfg_width / cfg_height as the port carries them
  const int width_bits = PipelineConfig::bitsFor(static_cast<std::uint32_t>(config_.max_width));
  const int row_bits = PipelineConfig::bitsFor(static_cast<std::uint32_t>(stereo::Limits::kMaxHeight - 1));
  const int height_bits = row_bits + 1;  // up to kMaxHeight
  const int x_bits = config_.columnBits();
  const int lag_bits = PipelineConfig::bitsFor(static_cast<std::uint32_t>(radius_) * (config_.max_width + 1u));
  // Delayed output: the lag r W + r + E, E = D - 1 with the check, + W + 1 with the median.
  const long long max_extra = config_.checkLag() +
                              (config_.sad.medianFilter() ? config_.max_width + 1 : 0);
  const int flush_bits = delayed_ ? PipelineConfig::bitsFor(static_cast<std::uint32_t>(
                                        radius_ * (config_.max_width + 1LL) + max_extra))
                                  : lag_bits;
  const int group_bits = PipelineConfig::bitsFor(static_cast<std::uint32_t>(sweeps_));  // counts 0 .. D / P
  const int credit_bits = PipelineConfig::bitsFor(static_cast<std::uint32_t>(output_fifo_depth_));
  const int left_beat = 8 + 2 + 2 * field_bits;  // pixel, sop, eop, the frame size fields
  const int right_beat = 8 + 2;
  const int slot_bits = 16 + x_bits + slotControlBits(config_);
  int radius_terms = 0;  // set bits of r: the adders of the constant product r W
  for (int v = radius_; v > 0; v >>= 1) radius_terms += v & 1;

  Resources r;
  // Input FIFOs: two write-enabled entries each, the head read through a 2:1 mux; per FIFO the count
  // (- taken + pushed: two 2-bit adders into its register), the head pointer and the ready register.
  r += registerBits(kInputFifoDepth * (left_beat + right_beat));
  r += mux(kInputFifoDepth, left_beat + right_beat, false);
  r += (adder(2, false) + adder(2, true) + counter(1) + registerBits(1)) * 2;
  // Frame-size check at startofpacket: width and height each against a lower and an upper bound.
  r += comparator(field_bits) * 4;
  // Frame size registers, loaded from the head at startofpacket through a 2:1 mux with the running frame's.
  r += mux(2, width_bits + height_bits, true);
  // Position: the admitted pixel's column and row (0 outside a frame), + 1 into the counters.
  r += glue(x_bits + row_bits) + adder(x_bits, true) + adder(row_bits, true);
  // End of row and of frame: W - 1 and H - 1 compared with the position.
  r += adder(width_bits, false) + equality(width_bits, false);
  r += adder(height_bits, false) + equality(height_bits, false);
  // The admitted pixel's output tag, against constants: emit (y > r, or y = r and x >= r), startofpacket
  // (y = r, x = r), validity (y >= 2r and x >= D - 1 + 2r).
  r += comparator(row_bits) * 2 + comparator(x_bits) * 2 + equality(row_bits, true) + equality(x_bits, true);
  // The pixel being swept: its two pixels, column and tag, loaded with the pair; its group counter, compared
  // with the first and the last group.
  r += registerBits(16 + x_bits + 4);
  r += counter(group_bits) + equality(group_bits, true) * 2;
  // Flush counter: loaded with the lag r W + r (a constant product: one adder per set bit of r, the last one
  // adding r; with delayed output the lag's longer count) or decremented per flushed pixel; zero and one detected.
  r += adder(lag_bits, false) * radius_terms + counter(flush_bits) + mux(2, flush_bits, false);
  r += equality(flush_bits, true) * 2;
  // Credits: in flight - returned + emitted into the register, compared with the output FIFO's depth.
  r += adder(credit_bits, false) + adder(credit_bits, true) + comparator(credit_bits);
  // The slot register, loaded from the swept or the admitted pixel, or cleared: one LUT per bit.
  r += mux(2, slot_bits, true);
  // Run state, sticky error and its code.
  r += registerBits(1 + 1 + 3);
  // Issue, emit, error priority and handshake decisions: an allowance (a guess, not derived).
  r += glue(kControlAllowanceLuts);
  if (delayed_) {
    // Delayed output. The emitted pixel's own column and row (it trails the input by the lag), and the flush's
    // stream column: three counters (the row counts to H, one bit more than the input's).
    r += counter(x_bits) * 2 + counter(height_bits);
    // Each column wraps at W: x + 1 compared with W on an adder of its own (one bit wider than the column, so
    // W itself is reachable), the wrapped value cleared (a LUT per bit); the row steps when the column wraps.
    r += (adder(x_bits + 1, false) + equality(x_bits + 1, false) + glue(x_bits)) * 2 + equality(x_bits, true);
    // The output's region rows [r, H - r), columns [D - 1 + r, W - r): y >= r and x >= D - 1 + r against
    // constants, y + r < H and x + r < W as an adder and a comparison each, ANDed into the validity.
    r += comparator(height_bits) + adder(height_bits + 1, false) + comparator(height_bits + 1);
    r += comparator(x_bits) + adder(x_bits + 1, false) + comparator(x_bits + 1) + glue(1);
    // The lag's extra terms: + E (a constant) and, with the median, + W.
    r += adder(flush_bits, false) * (config_.sad.medianFilter() ? 2 : 1);
    // The slot's column chooses among three sources (the swept pixel, the flushed column, zero): a LUT more per
    // bit than the 2:1 load counted above; the flushed output's validity register.
    r += glue(x_bits) + registerBits(1);
  }
  if (sgm_) {
    // SGM's slot fields: the centre column x - R, or x - R + W in a row's first R slots (two adders and a 2:1
    // mux), the neighbours' region bits against constants and W (x - 1 >= D - 1 + 2R, x + 1 < W, y - 1 >= 2R)
    // and the last-column flag, all loaded with the pair into the slot register beside its other fields.
    r += adder(x_bits, false) * 2 + mux(2, x_bits, false);
    r += comparator(x_bits) * 2 + comparator(row_bits) + equality(x_bits, false);
    r += mux(2, x_bits + stereo::sgm_path::kCount + 2, true);
  }
  return r;
}

void FrameController::clear() {
  left_fifo_.clear();
  right_fifo_.clear();
  state_ = ControllerState::kIdle;
  width_ = height_ = x_ = y_ = 0;
  pixel_active_ = false;
  next_group_ = 0;
  pixel_ends_frame_ = false;
  pixel_flush_ = 0;
  flush_remaining_ = 0;
  flush_index_ = 0;
  flush_column_ = 0;
  in_flight_ = 0;
}

void FrameController::raise(ProtocolError e) {
  if (!error_) code_ = e;
  error_ = true;
}

FrameController::Tag FrameController::tagOf(int x, int y) const {
  Tag t;
  const long long k = static_cast<long long>(y) * width_ + x;
  if (delayed_) return delayedTagOf(k);
  const long long lag = static_cast<long long>(radius_) * width_ + radius_;
  t.emit = k >= lag;
  t.sop = k == lag;
  t.eop = k - lag == static_cast<long long>(width_) * height_ - 1;  // no flush: lag 0 (window 1, SGM)
  t.invalid = !(y >= 2 * radius_ && x >= config_.sad.disparities - 1 + 2 * radius_);
  return t;
}

FrameController::Tag FrameController::delayedTagOf(long long k) const {
  Tag t;
  const long long lag = static_cast<long long>(radius_) * width_ + radius_ + extraLag();
  t.emit = k >= lag;
  t.sop = k == lag;
  t.eop = k - lag == static_cast<long long>(width_) * height_ - 1;  // lag 0: the frame's last pixel ends it
  // The output pixel's own position (the hardware's output counters).
  const long long m = k - lag;
  const long long ym = m / width_, xm = m % width_;
  t.invalid = !(ym >= radius_ && ym < height_ - radius_ && xm >= config_.sad.disparities - 1 + radius_ &&
                xm < width_ - radius_);
  return t;
}

void FrameController::setSgmFields(Slot& s) const {
  // The window's centre (x - R, y - R), its column modulo W (a row's first R slots centre on the row before).
  const int first_column = config_.sad.disparities - 1 + 2 * radius_;  // of a completing pixel with p in V
  const bool p_in = y_ >= 2 * radius_ && x_ >= first_column;
  const int centre = x_ >= radius_ ? x_ - radius_ : x_ - radius_ + width_;
  s.sgm_centre = static_cast<std::uint16_t>(centre);
  s.sgm_region = centre == width_ - 1 ? kSgmCentreLastColumn : 0u;
  if (!p_in) return;
  // q = (xc + dx, yc + dy) in V: the left neighbour needs xc - 1 >= D - 1 + R, the row above yc - 1 >= R, the
  // right one xc + 1 < W - R (rows below V and columns right of it are never reached).
  unsigned region = s.sgm_region | kSgmCentreInRegion;
  for (int i = 0; i < stereo::sgm_path::kCount; ++i) {
    const int dx = stereo::sgm_path::kDx[i], dy = stereo::sgm_path::kDy[i];
    const bool column_in = dx < 0 ? x_ - 1 >= first_column : dx > 0 ? x_ + 1 < width_ : true;
    const bool row_in = dy < 0 ? y_ - 1 >= 2 * radius_ : true;
    if (column_in && row_in) region |= 1u << i;
  }
  s.sgm_region = static_cast<std::uint16_t>(region);
}

bool FrameController::admitPair() {
  const Beat l = left_fifo_.front();
  const Beat r = right_fifo_.front();
  left_fifo_.pop();
  right_fifo_.pop();
  if (state_ == ControllerState::kIdle) {
    if (!(l.sop && r.sop)) {
      raise(ProtocolError::kMissingStartOfPacket);
      return false;
    }
    if (l.width < config_.sad.minWidth() || l.width > config_.max_width || l.height < config_.sad.minHeight() ||
        l.height > stereo::Limits::kMaxHeight || l.width < min_sgm_width_) {
      raise(ProtocolError::kUnsupportedFrameSize);
      return false;
    }
    state_ = ControllerState::kRun;
    width_ = l.width;
    height_ = l.height;
    x_ = y_ = 0;
  } else if (l.sop || r.sop) {
    raise(ProtocolError::kUnexpectedStartOfPacket);
  }
  const bool last = x_ == width_ - 1 && y_ == height_ - 1;
  if (l.eop != last || r.eop != last) raise(ProtocolError::kEndOfPacketMismatch);

  pixel_slot_ = Slot{};
  pixel_slot_.work = true;
  pixel_slot_.new_column = true;
  pixel_slot_.left_px = l.px;
  pixel_slot_.right_px = r.px;
  pixel_slot_.column = static_cast<std::uint16_t>(x_);
  pixel_tag_ = tagOf(x_, y_);
  pixel_ends_frame_ = last;
  pixel_flush_ = radius_ * width_ + radius_;
  if (sgm_) setSgmFields(pixel_slot_);
  if (delayed_) {
    pixel_slot_.pixel_valid = y_ >= 2 * radius_ && x_ >= config_.sad.disparities - 1 + 2 * radius_;
    pixel_flush_ += static_cast<int>(extraLag());
  }
  pixel_active_ = true;
  next_group_ = 0;
  if (last) {
    state_ = ControllerState::kIdle;
  } else if (++x_ == width_) {
    x_ = 0;
    ++y_;
  }
  return true;
}

void FrameController::tick() {
  if (reset.read()) {
    clear();
    error_ = false;
    code_ = ProtocolError::kNone;
    left.ready.write(false);
    right.ready.write(false);
    slot.write(Slot{});
    status_error.write(false);
    status_code.write(0);
    return;
  }
  if (credit_return.read()) --in_flight_;
  if (output_overflow.read()) raise(ProtocolError::kOutputOverflow);
  if (upstream_error.read()) raise(ProtocolError::kUpstreamError);

  // The next (pixel, group) to process, if any: the current pixel's next group, else a new pair.
  bool have_work = pixel_active_ && next_group_ < sweeps_;
  // With delayed output the flush runs alone: the next frame waits.
  const bool flush_alone = delayed_ && flush_remaining_ > 0;
  if (!have_work && !flush_alone && !left_fifo_.empty() && !right_fifo_.empty()) have_work = admitPair();
  const bool last_group = have_work && next_group_ == sweeps_ - 1;
  const bool work_emits = last_group && pixel_tag_.emit;
  // Where the decision to issue an emitting pixel is taken: at its last group, or with SGM at its first, so that
  // its groups then follow on consecutive slots (SgmAggregation re-serialises a pixel's sums at a fixed latency).
  // Once the first group is out nothing else can take the credit or start a flush before the last one.
  const bool gate = sgm_ ? have_work && next_group_ == 0 && pixel_tag_.emit : work_emits;
  const bool credit = in_flight_ < output_fifo_depth_;

  Slot s;
  bool issue_work = false;
  Tag tag;
  if (flush_remaining_ > 0) {
    // Border pixels of the previous frame go first; they ride on slots that emit nothing.
    issue_work = have_work && !gate;
    if (credit) {
      tag.emit = true;
      tag.invalid = true;
      tag.eop = flush_remaining_ == 1;
      --flush_remaining_;
      if (delayed_) {
        // The flushed output carries a stream position through the delaying blocks: its own validity, and the
        // column the position would have had (the slot's column, for the median's line buffer).
        const long long ym = flush_index_ / width_, xm = flush_index_ % width_;
        tag.invalid = !(ym >= radius_ && ym < height_ - radius_ && xm >= config_.sad.disparities - 1 + radius_ &&
                        xm < width_ - radius_);
        s.emit_from_work = true;
        s.column = static_cast<std::uint16_t>(flush_column_);
        flush_column_ = flush_column_ + 1 == width_ ? 0 : flush_column_ + 1;
        ++flush_index_;
      }
    }
  } else if (have_work && (!gate || credit)) {
    issue_work = true;
    if (work_emits) tag = pixel_tag_;
  }
  if (issue_work) {
    s = pixel_slot_;
    s.new_column = next_group_ == 0;
    s.group = static_cast<std::uint16_t>(next_group_);
    s.emit_from_work = work_emits && tag.emit;
    if (++next_group_ == sweeps_) {
      pixel_active_ = false;
      if (pixel_ends_frame_) {
        flush_remaining_ = pixel_flush_;
        flush_index_ = static_cast<long long>(width_) * height_ - pixel_flush_;
        flush_column_ = 0;  // position W H + j has column j mod W
      }
    }
  }
  if (tag.emit) {
    s.emit = true;
    s.out_invalid = tag.invalid;
    s.out_sop = tag.sop;
    s.out_eop = tag.eop;
    ++in_flight_;
  }
  slot.write(s);

  // Inputs land in the FIFOs after this edge's decision (one register stage).
  if (left.valid.read() && left.ready.read())
    left_fifo_.push(Beat{left.data.read(), left.sop.read(), left.eop.read(), cfg_width.read(), cfg_height.read()});
  if (right.valid.read() && right.ready.read())
    right_fifo_.push(Beat{right.data.read(), right.sop.read(), right.eop.read(), 0, 0});
  loadOnChange(left.ready, !left_fifo_.full());
  loadOnChange(right.ready, !right_fifo_.full());

  trace_state_ = static_cast<int>(state_);
  if (status_error.read() != error_) {
    status_error.write(error_);
    status_code.write(static_cast<std::uint8_t>(code_));
  }
}

}  // namespace rtl
