#include "census_transform.hpp"

#include <algorithm>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "stereo/errors.hpp"

namespace rtl {

CensusTransform::CensusTransform(sc_core::sc_module_name name, const stereo::PipelineConfig& config,
                                 int census_window, Image image)
    : ClockedBlock(name, clk),
      c_(census_window),
      image_(image),
      slot_control_bits_(cost::slotControlBits(config)),
      column_bits_(config.columnBits()),
      ram_(config.max_width, std::max(1, census_window - 1)),
      window_((static_cast<std::size_t>(census_window) * census_window + 15) / 16 * 16, 0) {
  if (census_window < 3 || census_window > 9 || census_window % 2 == 0)
    throw stereo::ConfigError("CensusTransform: the census window must be odd, 3..9");
#if defined(__SSE2__)
  if (c_ * c_ <= 64) {
    column_spread_.assign(std::size_t{1} << c_, 0);
    for (std::size_t v = 0; v < column_spread_.size(); ++v)
      for (int j = 0; j < c_; ++j)
        if ((v >> j) & 1u) column_spread_[v] |= std::uint64_t{1} << (j * c_);
  }
#endif
}

MemoryFootprint CensusTransform::footprint() const { return packIntoM4k(ram_.depth(), (c_ - 1) * 8); }

Resources CensusTransform::estimate() const {
  const int bits = vectorBits();
  Resources r = cost::memory(ram_.depth(), (c_ - 1) * 8);
  // The slot (its control bits and its column, which is also stage 1's write-back address) through the three
  // stages (the RAM's read-address register is the M4K's own).
  r += cost::registerBits(3LL * (slot_control_bits_ + column_bits_));
  // Stage 1: the pixel. Stage 2: the c x c window (the new column from the RAM word and the pixel).
  r += cost::registerBits(8 + 8LL * c_ * c_);
  // Stage 3: c^2 - 1 comparators against the centre, each answer registered in its last LE: the vector register.
  r += cost::comparator(8, true) * bits;
  return r;
}

void CensusTransform::trace(sc_core::sc_trace_file* tf) const {
  const std::string p = name();
  sc_core::sc_trace(tf, trace_read_address_, p + ".ram_read_address");
  sc_core::sc_trace(tf, out_.vector.lo, p + ".census_lo");
  sc_core::sc_trace(tf, out_.vector.hi, p + ".census_hi");
}

CensusVector CensusTransform::transform() const {
  const int k = c_ / 2;
  const std::uint8_t centre = window_[static_cast<std::size_t>(k * c_ + k)];
  CensusVector v;
  int n = 0;
  for (int j = 0; j < c_; ++j)
    for (int i = 0; i < c_; ++i) {
      if (i == k && j == k) continue;
      // The comparator's output as a bit, not a branch: on a real image it is as often 1 as 0.
      const std::uint64_t bit = window_[static_cast<std::size_t>(i * c_ + j)] < centre ? 1u : 0u;
      if (n < 64)
        v.lo |= bit << n;
      else
        v.hi |= bit << (n - 64);
      ++n;
    }
  return v;
}

CensusVector CensusTransform::transformPacked() const {
  CensusVector v;
#if defined(__SSE2__)
  const int k = c_ / 2;
  const int n = c_ * c_;
  const std::uint8_t centre = window_[static_cast<std::size_t>(k * c_ + k)];
  // Unsigned a < b as signed (a ^ 0x80) < (b ^ 0x80): bit i * c + j of `less` is window_[i * c + j] < centre.
  const __m128i flip = _mm_set1_epi8(static_cast<char>(0x80));
  const __m128i c = _mm_xor_si128(_mm_set1_epi8(static_cast<char>(centre)), flip);
  std::uint64_t less = 0;
  for (int b = 0; b < n; b += 16) {
    const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(window_.data() + b));
    const auto mask = static_cast<std::uint32_t>(_mm_movemask_epi8(_mm_cmplt_epi8(_mm_xor_si128(x, flip), c)));
    less |= std::uint64_t{mask} << b;
  }
  // Column-major to row-major (bit j * c + i), then the centre's bit left out.
  const std::uint64_t column_mask = (std::uint64_t{1} << c_) - 1;
  std::uint64_t row_major = 0;
  for (int i = 0; i < c_; ++i) row_major |= column_spread_[(less >> (i * c_)) & column_mask] << i;
  const int centre_bit = k * c_ + k;
  const std::uint64_t below = (std::uint64_t{1} << centre_bit) - 1;
  v.lo = (row_major & below) | ((row_major >> 1) & ~below & ((std::uint64_t{1} << (n - 1)) - 1));
#endif
  return v;
}

void CensusTransform::tick() {
  if (reset.read()) {
    stage1_slot_ = stage2_slot_ = Slot{};
    std::fill(window_.begin(), window_.end(), 0);
    out_ = CensusBeat{};
    census.write(out_);
    return;
  }
  const int held = c_ - 1;
  // Stage 3: the comparators on the window loaded at the previous edge.
  if (stage2_slot_.new_column) out_.vector = column_spread_.empty() ? transform() : transformPacked();
  out_.slot = stage2_slot_;
  // Stage 2: the RAM word read at the previous edge and the registered pixel form the column; it enters the
  // window and goes back to the RAM shifted by one row.
  if (stage1_slot_.new_column) {
    const std::uint8_t* q = ram_.q();
    std::copy(window_.begin() + c_, window_.begin() + c_ * c_, window_.begin());
    std::uint8_t* column = &window_[static_cast<std::size_t>((c_ - 1) * c_)];
    std::copy(q, q + held, column);
    column[held] = stage1_px_;
    ram_.write(stage1_slot_.column, column + 1);
  }
  stage2_slot_ = stage1_slot_;
  // Stage 1: register the slot and its pixel, issue the read of its column.
  const Slot slot = slot_in.read();
  if (slot.new_column) {
    ram_.read(slot.column);
    trace_read_address_ = slot.column;
  }
  stage1_slot_ = slot;
  stage1_px_ = image_ == Image::kLeft ? slot.left_px : slot.right_px;
  census.write(out_);
}

}  // namespace rtl
