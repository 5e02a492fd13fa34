#include "line_buffer.hpp"

#include <algorithm>

namespace rtl {

LineBuffer::LineBuffer(sc_core::sc_module_name name, const stereo::PipelineConfig& config, Image image)
    : ClockedBlock(name, clk),
      window_(config.sad.window),
      image_(image),
      slot_control_bits_(cost::slotControlBits(config)),
      column_bits_(config.columnBits()),
      ram_(config.max_width, config.sad.window - 1) {
}

MemoryFootprint LineBuffer::footprint() const { return packIntoM4k(ram_.depth(), ram_.wordBytes() * 8); }

Resources LineBuffer::estimate() const {
  // The RAM's address and write-data registers are the M4K's own input registers. Stage 1 holds the slot's
  // control bits, the write-back address (the column) and the pixel; stage 2 the w-pixel column and the slot.
  return cost::memory(ram_.depth(), ram_.wordBytes() * 8) +
         cost::registerBits(slot_control_bits_ + column_bits_ + 8) +
         cost::registerBits(8LL * window_ + slot_control_bits_);
}

void LineBuffer::trace(sc_core::sc_trace_file* tf) const {
  const std::string p = name();
  sc_core::sc_trace(tf, trace_read_address_, p + ".ram_read_address");
  sc_core::sc_trace(tf, trace_write_address_, p + ".ram_write_address");
}

void LineBuffer::tick() {
  if (reset.read()) {
    stage1_slot_ = Slot{};
    column_.slot = Slot{};
    column_out.write(column_);
    return;
  }
  const int held = window_ - 1;
  // Stage 2: the word read at the previous edge plus the registered pixel form the column; the word goes back
  // shifted by one row.
  std::array<std::uint8_t, kColumnLanes> word_back{};
  const bool write_back = stage1_slot_.new_column;
  if (write_back) {
    const std::uint8_t* q = ram_.q();
    std::copy(q, q + held, column_.px.begin());
    column_.px[held] = stage1_px_;
    std::copy(column_.px.begin() + 1, column_.px.begin() + window_, word_back.begin());
  }
  column_.slot = stage1_slot_;
  // Stage 1: register the slot and issue the read of its column (read before write: old-data semantics).
  const Slot slot = slot_in.read();
  if (slot.new_column) {
    ram_.read(slot.column);
    trace_read_address_ = slot.column;
  }
  if (write_back) {
    ram_.write(stage1_slot_.column, word_back.data());
    trace_write_address_ = stage1_slot_.column;
  }
  stage1_slot_ = slot;
  stage1_px_ = image_ == Image::kLeft ? slot.left_px : slot.right_px;
  column_out.write(column_);
}

}  // namespace rtl
