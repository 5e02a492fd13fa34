#include "bm_lr_check.hpp"

#include <cstdlib>

#include "stereo/errors.hpp"

namespace rtl {

namespace {

int checkedMaxDiff(const stereo::PipelineConfig& config) {
  if (!config.bmLeftRightCheck())
    throw stereo::ConfigError("BmLrCheck: the OpenCV mode with disp12MaxDiff >= 0 only");
  return config.bm.disp12_max_diff;
}

}  // namespace

BmLrCheck::BmLrCheck(sc_core::sc_module_name name, const stereo::PipelineConfig& config)
    : ClockedBlock(name, clk),
      config_(config),
      disparities_(config.sad.disparities),
      groups_(config.sweeps()),
      max_diff_(checkedMaxDiff(config)),
      open_(static_cast<std::size_t>(config.sad.disparities)),
      left_(static_cast<std::size_t>(config.sad.disparities)),
      even_(config.sad.disparities, DisparityCell::kBytes),
      odd_(config.sad.disparities, DisparityCell::kBytes) {}

bool BmLrCheck::rejects(int v, bool voted0, int code0, bool voted1, int code1, int max_diff) {
  const int tolerance = 16 * max_diff;
  const auto disagrees = [&](bool voted, int code) { return voted && std::abs(code - v) > tolerance; };
  return disagrees(voted0, code0) && disagrees(voted1, code1);
}

void BmLrCheck::clear() {
  for (Vote& e : open_) e = Vote{};
  for (Left& l : left_) l = Left{};
  open_head_ = left_head_ = next_position_ = 0;
  voted_ = read_ = Stage{};
  read_bank0_ = 0;
  same_column_ = false;
  out_ = WinnerBeat{};
}

void BmLrCheck::tick() {
  if (reset.read()) {
    clear();
    rejected_ = 0;
    checked.write(out_);
    return;
  }
  // Check stage: the pixel whose two words the banks show now.
  out_.slot = read_.slot;
  if (read_.position) {
    bool valid = read_.pixel.valid;
    if (valid) {
      const DisparityCell w0 = DisparityCell::load((read_bank0_ == 0 ? even_ : odd_).q());
      const DisparityCell w1 = same_column_ ? w0 : DisparityCell::load((read_bank0_ == 0 ? odd_ : even_).q());
      if (rejects(read_.pixel.code, w0.valid, w0.disparity, w1.valid, w1.disparity, max_diff_)) {
        valid = false;
        ++rejected_;
      }
    }
    out_.disparity = read_.pixel.code;
    out_.cost = 0;
    out_.slot.pixel_valid = valid;
  }
  // Read stage: the words at p - j0 and p - j1, final since the vote stage wrote p at the last edge.
  read_ = voted_;
  if (voted_.position && voted_.pixel.valid) {
    const int v = voted_.pixel.code;
    const int j0 = v >> 4, j1 = (v + 15) >> 4;
    const int q0 = wrap(voted_.at - j0), q1 = wrap(voted_.at - j1);
    bank(q0).read(q0 / 2);
    same_column_ = j0 == j1;
    if (!same_column_) bank(q1).read(q1 / 2);
    read_bank0_ = q0 % 2;
  }
  // Vote stage: a stream position shifts the open votes, takes its pixel's vote, retires position s - D + 1.
  const WinnerBeat& w = coded.read();
  voted_ = Stage{};
  voted_.slot = w.slot;
  if (endsPixel(w.slot, groups_)) {
    open_head_ = open_head_ == 0 ? disparities_ - 1 : open_head_ - 1;
    open(0) = Vote{};
    if (w.slot.pixel_valid) {
      Vote& e = open(voteOffset(w.disparity));
      if (!e.voted || w.cost < e.cost) e = Vote{w.cost, w.disparity, true};
    }
    const Vote& done = open(disparities_ - 1);
    const int retired = wrap(next_position_ - (disparities_ - 1));
    std::uint8_t word[DisparityCell::kBytes];
    DisparityCell{done.code, done.voted}.store(word);
    bank(retired).write(retired / 2, word);
    left_head_ = left_head_ == 0 ? disparities_ - 1 : left_head_ - 1;
    left_[static_cast<std::size_t>(left_head_)] = Left{w.disparity, w.slot.pixel_valid};
    voted_.position = true;
    voted_.pixel = left_[static_cast<std::size_t>((left_head_ + disparities_ - 1) % disparities_)];
    voted_.at = retired;
    next_position_ = next_position_ + 1 == 2 * disparities_ ? 0 : next_position_ + 1;
  }
  checked.write(out_);
}

long long BmLrCheck::registerBits() const {
  const long long cb = config_.costBits();
  const long long ob = config_.bmConfig().outputBits();
  const long long pb = stereo::PipelineConfig::bitsFor(static_cast<std::uint32_t>(2 * disparities_ - 1));
  const long long control = cost::slotControlBits(config_) + 1;  // with pixel_valid
  const long long d = disparities_;
  return d * (cb + ob + 1) + (d - 1) * (ob + 1) + pb + 2 * (control + 1 + ob + 1 + pb) + 2 + 32 + (ob + control);
}

MemoryFootprint BmLrCheck::footprint() const {
  MemoryFootprint bank = packIntoM4k(disparities_, config_.bmConfig().outputBits() + 1);
  MemoryFootprint f = bank;
  f += bank;
  return f;
}

Resources BmLrCheck::estimate() const {
  using namespace cost;
  const int cb = config_.costBits();
  const int ob = config_.bmConfig().outputBits();
  const int pb = stereo::PipelineConfig::bitsFor(static_cast<std::uint32_t>(2 * disparities_ - 1));
  const int control = slotControlBits(config_) + 1;
  Resources r;
  // The open votes: each bit a registered 3:1 choice of the shifted-in neighbour, itself and the vote (two LUTs
  // per bit, as LrCheck's running winners); the vote's entry through a D:1 select into the strict compare; the
  // (v + 8) >> 4 adder and the D-way decode of the load.
  r += mux(3, (cb + ob + 1) * disparities_, true);
  r += mux(disparities_, cb + 1, false) + comparator(cb) + adder(ob, false);
  r += glue(lutTree(disparities_) + disparities_);
  // The left codes' delay line (D - 1 pixels), the position counter, the retired word's write address.
  r += cost::registerBits(static_cast<long long>(disparities_ - 1) * (ob + 1));
  r += counter(pb) + adder(pb, false);
  // The row memory: two banks of D words.
  r += memory(disparities_, ob + 1) * 2;
  // Read stage: (v + 15) >> 4 and the two addresses p - j0, p - j1; its register (slot, pixel, position).
  r += adder(ob, false) + adder(pb, false) * 2 + mux(2, pb - 1, false) * 2;
  r += cost::registerBits(2LL * (control + 1 + ob + 1 + pb) + 2);
  // The check: two |code - v| against the constant 16 N, the voted bits, the valid flag.
  r += (absoluteDifference(ob) + comparator(ob)) * 2 + glue(2);
  // The rejection counter and the output register (code, slot control bits, pixel_valid).
  r += counter(32);
  r += cost::registerBits(ob + control);
  return r;
}

void BmLrCheck::trace(sc_core::sc_trace_file* tf) const {
  const std::string p = name();
  sc_trace(tf, out_, p + ".checked");
  sc_core::sc_trace(tf, out_.slot.pixel_valid, p + ".pixel_valid");
  sc_core::sc_trace(tf, rejected_, p + ".rejected");
}

}  // namespace rtl
