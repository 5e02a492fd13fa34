#include "pixel_source.hpp"

namespace tb {

PixelSource::PixelSource(sc_core::sc_module_name name, const SourceFrames& frames, double gap_probability,
                         std::uint64_t seed)
    : ClockedBlock(name, clk),
      frames_(frames),
      frame_count_(frames.count()),
      gap_probability_(gap_probability),
      rng_(seed) {}

const SourceFrame& PixelSource::current() {
  if (current_.pixels == nullptr) current_ = frames_.frame(frame_);
  return current_;
}

void PixelSource::present() {
  const SourceFrame& f = current();
  const long long last = static_cast<long long>(f.width) * f.height - 1;
  // Each signal is written only when its value changes (a write costs the kernel even when equal): the framing and
  // size signals change rarely, and neighbouring pixels are often equal.
  rtl::loadOnChange(out.data, f.pixels[index_]);
  rtl::loadOnChange(out.sop, index_ == 0);
  rtl::loadOnChange(out.eop, index_ == last);
  if (index_ == 0) {
    cfg_width.write(static_cast<std::uint16_t>(f.width));
    cfg_height.write(static_cast<std::uint16_t>(f.height));
  }
  rtl::loadOnChange(out.valid, true);
}

void PixelSource::tick() {
  if (reset.read()) {
    rtl::loadOnChange(out.valid, false);
    return;
  }
  const bool holding = out.valid.read();
  if (holding && !out.ready.read()) return;  // rule 2: hold the beat until it moves
  if (holding) {
    const SourceFrame& f = current();
    if (++index_ == static_cast<long long>(f.width) * f.height) {
      index_ = 0;
      ++frame_;
      current_ = SourceFrame{};
    }
  }
  const bool gap = gap_probability_ > 0.0 &&
                   std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < gap_probability_;
  if (finished() || gap) {
    out.valid.write(false);
    out.sop.write(false);
    out.eop.write(false);
    return;
  }
  present();
}

}  // namespace tb
