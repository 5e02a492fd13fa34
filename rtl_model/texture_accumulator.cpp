#include "texture_accumulator.hpp"

#include <algorithm>
#include <cstdlib>

#include "window_sum.hpp"

namespace rtl {

TextureAccumulator::TextureAccumulator(sc_core::sc_module_name name, const stereo::PipelineConfig& config)
    : ClockedBlock(name, clk),
      config_(config),
      window_(config.sad.window),
      cap_(config.bm.prefilter_cap),
      mask_(config.bmConfig().textureSumBits() >= 32 ? 0xFFFFFFFFu
                                                      : (1u << config.bmConfig().textureSumBits()) - 1u),
      history_(static_cast<std::size_t>(config.sad.window), 0) {
}

void TextureAccumulator::tick() {
  if (reset.read()) {
    stage1_slot_ = stage2_slot_ = Slot{};
    column_sum_ = 0;
    std::fill(history_.begin(), history_.end(), 0);
    oldest_ = 0;
    out_ = TextureBeat{};
    texture.write(out_);
    return;
  }
  // Stage 3: the window sum, on the pixel's first group (the texture does not depend on the disparity).
  out_.slot = stage2_slot_;
  if (stage2_slot_.work && stage2_slot_.new_column) {
    out_.texture = slideWindowSum(out_.texture, history_[static_cast<std::size_t>(oldest_)], column_sum_, mask_);
    oldest_ = oldest_ + 1 == window_ ? 0 : oldest_ + 1;
  }
  // Stage 2: the column sum of |P_L - cap|.
  if (stage1_slot_.work && stage1_slot_.new_column) {
    std::uint32_t sum = 0;
    for (int k = 0; k < window_; ++k) sum += static_cast<std::uint32_t>(std::abs(column_[k] - cap_));
    column_sum_ = sum;
  }
  stage2_slot_ = stage1_slot_;
  // Stage 1: the column register.
  const ColumnBeat& in = left_column.read();
  if (in.slot.new_column) column_ = in.px;
  stage1_slot_ = in.slot;
  texture.write(out_);
}

}  // namespace rtl

namespace rtl {

Resources TextureAccumulator::estimate() const {
  const stereo::BmConfig bm = config_.bmConfig();
  const int pixel_bits = bm.prefilteredBits();
  const int column_bits = stereo::bitsFor(static_cast<std::uint32_t>(window_) * static_cast<std::uint32_t>(cap_));
  Resources r;
  r += cost::registerBits(static_cast<long long>(window_) * pixel_bits);  // the column register
  // |P - cap| against a constant: upper estimate as a full absolute difference.
  r += cost::absoluteDifference(pixel_bits) * window_;
  r += cost::adderTree(window_, pixel_bits, true);
  r += cost::adder(bm.textureSumBits(), false) + cost::adder(bm.textureSumBits(), true);
  r += cost::registerBits(static_cast<long long>(window_) * column_bits);  // the column-sum history
  r += cost::registerBits(2LL * cost::slotControlBits(config_));          // slot stages 1 and 2
  return r;
}

}  // namespace rtl
