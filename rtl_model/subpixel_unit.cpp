#include "subpixel_unit.hpp"

namespace rtl {

SubpixelUnit::SubpixelUnit(sc_core::sc_module_name name, const stereo::PipelineConfig& config)
    : ClockedBlock(name, clk), config_(config), disparities_(config.sad.disparities), carry_cost_(config.bmLeftRightCheck()) {}

int SubpixelUnit::fraction(std::uint32_t prev, std::uint32_t best, std::uint32_t next) {
  const long long p = prev, m = best, n = next;
  const long long den = p + n - 2 * m + (p > n ? p - n : n - p);
  return den != 0 ? static_cast<int>(256 * (p - n) / den) : 0;
}

std::uint16_t SubpixelUnit::encode(int disparity, int frac) {
  return static_cast<std::uint16_t>((256 * disparity + frac + 15) >> 4);
}

void SubpixelUnit::tick() {
  if (reset.read()) {
    for (Stage& s : stage_) s.slot = Slot{};
    out_ = WinnerBeat{};
    winner.write(out_);
    return;
  }
  // Encoder: the last divider stage's quotient with its sign.
  const Stage& done = stage_[kQuotientBits];
  out_.slot = done.slot;
  if (done.slot.emit_from_work) {
    const int frac = done.negative ? -done.quotient : done.quotient;
    out_.disparity = encode(done.disparity, frac);
    if (carry_cost_) out_.cost = done.best;
  }
  // Divider stages, last first: stage i decides quotient bit kQuotientBits - i.
  for (int i = kQuotientBits; i >= 1; --i) {
    Stage s = stage_[static_cast<std::size_t>(i - 1)];
    const int bit = kQuotientBits - i;
    const std::uint64_t shifted = s.divisor << bit;
    if (s.divisor != 0 && s.remainder >= shifted) {
      s.remainder -= shifted;
      s.quotient |= 1 << bit;
    }
    stage_[static_cast<std::size_t>(i)] = s;
  }
  // Operand stage.
  const CheckedBeat& c = checked.read();
  Stage& op = stage_[0];
  op = Stage{};
  op.slot = c.slot;
  op.disparity = c.disparity;
  if (carry_cost_) op.best = c.best;
  if (c.slot.emit_from_work && c.disparity > 0 && c.disparity < disparities_ - 1) {
    const long long p = c.prev, m = c.best, n = c.next;
    const long long diff = p - n;
    op.negative = diff < 0;
    op.remainder = static_cast<std::uint64_t>(256 * (diff < 0 ? -diff : diff));
    op.divisor = static_cast<std::uint64_t>(p + n - 2 * m + (diff < 0 ? -diff : diff));
  }
  winner.write(out_);
}

}  // namespace rtl

namespace rtl {

Resources SubpixelUnit::estimate() const {
  const int cost_bits = config_.costBits();
  const int wide = cost_bits + kQuotientBits + 2;  // 256 |p - n| and the shifted divisor
  // With the left-right check every stage also carries the winning cost (its vote's weight) and pixel_valid.
  const int per_stage = config_.disparityBits() + 1 + kQuotientBits + cost::slotControlBits(config_) +
                        (carry_cost_ ? cost_bits + 1 : 0);
  Resources r;
  // Operands: |p - n|, p + n, - 2 m, the sum: den and 256 |p - n| (a shift) into the operand register.
  r += cost::absoluteDifference(cost_bits) + cost::adder(cost_bits + 1, false) * 2 + cost::adder(cost_bits + 2, true);
  // Each divider stage: a trial subtraction and the remainder's select, registered, plus the carried fields.
  r += (cost::adder(wide, false) + cost::mux(2, wide, true)) * kQuotientBits;
  r += cost::registerBits(static_cast<long long>(kQuotientBits + 1) * (per_stage + cost_bits + 2));
  // Encoder: 256 d + frac + 15, shifted, into the output register.
  r += cost::adder(config_.bmConfig().outputBits(), true);
  return r;
}

}  // namespace rtl
