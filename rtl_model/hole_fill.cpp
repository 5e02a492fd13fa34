#include "hole_fill.hpp"

#include <algorithm>

namespace rtl {

HoleFill::HoleFill(sc_core::sc_module_name name, const stereo::PipelineConfig& config)
    : ClockedBlock(name, clk), config_(config), margin_(config.sad.margin()), ram_(config.max_width, Cell::kBytes) {}

MemoryFootprint HoleFill::footprint() const { return packIntoM4k(ram_.depth(), config_.disparityBits() + 1); }

Resources HoleFill::estimate() const {
  using namespace cost;
  const int db = config_.disparityBits();
  const int control = slotControlBits(config_);
  const int run_bits = stereo::bitsFor(static_cast<std::uint32_t>(margin_ + 1));
  Resources r = memory(ram_.depth(), db + 1);
  // Stage 1: the beat (slot control bits, column, disparity, the valid inputs) and its event flag.
  r += registerBits(control + config_.columnBits() + db + 1 + 1);
  // Stage 2: the run counter and its comparator with m, the frame flag, the previous pixel, and the 3:1 choice
  // (own, previous, above) of disparity and valid into the output register with the slot.
  r += counter(run_bits) + comparator(run_bits) + registerBits(1);
  r += registerBits(db + 1);
  r += mux(3, db + 1, true) + registerBits(control);
  return r;
}

void HoleFill::trace(sc_core::sc_trace_file* tf) const {
  const std::string p = name();
  sc_trace(tf, out_, p + ".out");
  sc_core::sc_trace(tf, out_.slot.pixel_valid, p + ".pixel_valid");
  sc_core::sc_trace(tf, outside_run_, p + ".outside_run");
}

void HoleFill::tick() {
  if (reset.read()) {
    stage1_ = WinnerBeat{};
    stage1_event_ = false;
    previous_ = Cell{};
    outside_run_ = margin_ + 1;
    frame_has_region_ = false;
    out_ = WinnerBeat{};
    out.write(out_);
    return;
  }
  // Stage 2: the output pixel registered at the previous edge, with the word of its column (the pixel above).
  out_ = stage1_;
  if (stage1_event_) {
    const Slot& s = stage1_.slot;
    if (s.out_sop) {
      outside_run_ = margin_ + 1;
      frame_has_region_ = false;
    }
    const bool in_region = !s.out_invalid;
    const bool valid = in_region && s.emit_from_work && s.pixel_valid;
    const Cell above = Cell::load(ram_.q());
    Cell result{stage1_.disparity, valid};
    if (in_region) {
      outside_run_ = 0;
      frame_has_region_ = true;
      if (!valid && previous_.valid) result = previous_;
    } else {
      outside_run_ = std::min(outside_run_ + 1, margin_ + 1);
      if (outside_run_ <= margin_)
        result = previous_;
      else if (frame_has_region_ && above.valid)
        result = above;
      else
        result = Cell{stage1_.disparity, false};
    }
    if (result.valid && !valid) ++filled_;
    out_.disparity = result.disparity;
    out_.slot.pixel_valid = result.valid;
    if (result.valid) {
      out_.slot.out_invalid = false;
      out_.slot.emit_from_work = true;
    }
    previous_ = result;
    std::uint8_t word[Cell::kBytes];
    result.store(word);
    ram_.write(s.column, word);
  }
  // Stage 1: register the beat and issue the read of its column.
  const WinnerBeat& b = in.read();
  stage1_ = b;
  stage1_event_ = b.slot.emit;
  if (stage1_event_) ram_.read(b.slot.column);
  out.write(out_);
}

}  // namespace rtl
