#include "line_buffer.hpp"

#include <algorithm>

namespace rtl {

LineBuffer::LineBuffer(sc_core::sc_module_name name, const stereo::PipelineConfig& config, Image image)
    : LineBuffer(name, config, image, MatchingCost::of(config)) {}

LineBuffer::LineBuffer(sc_core::sc_module_name name, const stereo::PipelineConfig& config, Image image,
                       MatchingCost cost)
    : ClockedBlock(name, clk),
      window_(config.sad.window),
      image_(image),
      cost_(cost),
      element_bits_(cost.elementBits()),
      element_bytes_((cost.elementBits() + 7) / 8),
      slot_control_bits_(cost::slotControlBits(config)),
      column_bits_(config.columnBits()),
      ram_(config.max_width, (config.sad.window - 1) * ((cost.elementBits() + 7) / 8)) {
}

MemoryFootprint LineBuffer::footprint() const {
  return packIntoM4k(ram_.depth(), (window_ - 1) * element_bits_);
}

Resources LineBuffer::estimate() const {
  // The RAM's address and write-data registers are the M4K's own input registers. Stage 1 holds the slot's
  // control bits, the write-back address (the column) and the pixel; stage 2 the w-pixel column and the slot.
  return cost::memory(ram_.depth(), (window_ - 1) * element_bits_) +
         cost::registerBits(slot_control_bits_ + column_bits_ + element_bits_) +
         cost::registerBits(static_cast<long long>(element_bits_) * window_ + slot_control_bits_);
}

void LineBuffer::trace(sc_core::sc_trace_file* tf) const {
  const std::string p = name();
  sc_core::sc_trace(tf, trace_read_address_, p + ".ram_read_address");
  sc_core::sc_trace(tf, trace_write_address_, p + ".ram_write_address");
}

namespace {

// A census vector as `bytes` little-endian bytes of a RAM word, and back (bytes <= 16: lo's bytes, then hi's).
// Bytes is B where it is known when compiling (the vectors of c = 3, 5, 7, 9: 1, 3, 6 and 10 bytes), so the loops
// unroll into shifts; 0 takes `bytes`.
template <int B>
CensusVector unpackVector(const std::uint8_t* from, std::size_t bytes) {
  const std::size_t n = B > 0 ? static_cast<std::size_t>(B) : bytes;
  CensusVector v;
  for (std::size_t b = 0; b < n; ++b) {
    const std::uint64_t byte = from[b];
    if (b < 8)
      v.lo |= byte << (8 * b);
    else
      v.hi |= byte << (8 * (b - 8));
  }
  return v;
}

template <int B>
void packVector(const CensusVector& v, std::size_t bytes, std::uint8_t* to) {
  const std::size_t n = B > 0 ? static_cast<std::size_t>(B) : bytes;
  for (std::size_t b = 0; b < n; ++b)
    to[b] = static_cast<std::uint8_t>(b < 8 ? v.lo >> (8 * b) : v.hi >> (8 * (b - 8)));
}

// Stage 2's column: the w - 1 vectors of the RAM word q, then the registered vector; and the word written back,
// the column's last w - 1 vectors.
template <int B>
void shiftColumn(const std::uint8_t* q, const CensusVector& newest, int window, std::size_t bytes,
                 CensusColumnBeat& column, std::uint8_t* word_back) {
  const int held = window - 1;
  for (int i = 0; i < held; ++i)
    column.v[static_cast<std::size_t>(i)] = unpackVector<B>(q + static_cast<std::size_t>(i) * bytes, bytes);
  column.v[static_cast<std::size_t>(held)] = newest;
  for (int i = 1; i < window; ++i)
    packVector<B>(column.v[static_cast<std::size_t>(i)], bytes, word_back + static_cast<std::size_t>(i - 1) * bytes);
}

}  // namespace

void LineBuffer::tickCensus() {
  if (reset.read()) {
    stage1_slot_ = Slot{};
    census_column_.slot = Slot{};
    census_out->write(census_column_);
    return;
  }
  const std::size_t bytes = static_cast<std::size_t>(element_bytes_);
  // Stage 2: the word read at the previous edge (w - 1 vectors, each element_bytes_ little-endian bytes) and the
  // registered vector form the column; the word goes back shifted by one row.
  const bool write_back = stage1_slot_.new_column;
  // Only the first (w - 1) x element_bytes_ bytes are written and stored (the RAM's word).
  std::array<std::uint8_t, kColumnLanes * 16> word_back;
  if (write_back) {
    const std::uint8_t* q = ram_.q();
    switch (bytes) {
      case 1: shiftColumn<1>(q, stage1_vector_, window_, bytes, census_column_, word_back.data()); break;
      case 3: shiftColumn<3>(q, stage1_vector_, window_, bytes, census_column_, word_back.data()); break;
      case 6: shiftColumn<6>(q, stage1_vector_, window_, bytes, census_column_, word_back.data()); break;
      case 10: shiftColumn<10>(q, stage1_vector_, window_, bytes, census_column_, word_back.data()); break;
      default: shiftColumn<0>(q, stage1_vector_, window_, bytes, census_column_, word_back.data()); break;
    }
  }
  census_column_.slot = stage1_slot_;
  // Stage 1: register the slot and its vector, issue the read of its column.
  const CensusBeat& in = census_in->read();
  if (in.slot.new_column) {
    ram_.read(in.slot.column);
    trace_read_address_ = in.slot.column;
  }
  if (write_back) {
    ram_.write(stage1_slot_.column, word_back.data());
    trace_write_address_ = stage1_slot_.column;
  }
  stage1_slot_ = in.slot;
  stage1_vector_ = in.vector;
  census_out->write(census_column_);
}

void LineBuffer::tick() {
  if (cost_.census) {
    tickCensus();
    return;
  }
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
