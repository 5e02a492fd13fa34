#include "scoreboard.hpp"

namespace tb {

namespace {
constexpr std::size_t kKeptMismatches = 10;
}

Scoreboard::Scoreboard(const std::vector<stereo::DisparityMap>& expected) : expected_(expected) {
  for (const stereo::DisparityMap& e : expected) {
    stereo::DisparityMap out;
    out.frac_bits = e.frac_bits;
    out.value = cv::Mat1s::zeros(e.value.size());
    out.valid = cv::Mat1b::zeros(e.value.size());
    outputs_.push_back(out);
    cycles_.emplace_back(static_cast<std::size_t>(e.value.total()), -1);
    total_ += static_cast<long long>(e.value.total());
  }
  abandoned_.assign(expected.size(), false);
  received_per_frame_.assign(expected.size(), 0);
  // Filled once outputs_ and cycles_ no longer move. The expected maps are read by beat index: made continuous
  // (a copy only where a map is a view into a larger one).
  for (std::size_t f = 0; f < expected.size(); ++f) {
    const stereo::DisparityMap& e = expected[f];
    FrameMaps m;
    m.expected_value = e.value.isContinuous() ? e.value : e.value.clone();
    m.expected_valid = e.valid.isContinuous() ? e.valid : e.valid.clone();
    m.width = e.value.cols;
    m.value = outputs_[f].value.ptr<short>();
    m.valid = outputs_[f].valid.ptr<std::uint8_t>();
    m.cycles = cycles_[f].data();
    maps_.push_back(m);
  }
}

void Scoreboard::abandon(int frame) {
  const std::size_t f = static_cast<std::size_t>(frame);
  if (abandoned_[f]) return;
  abandoned_[f] = true;
  total_ -= static_cast<long long>(expected_[f].value.total()) - received_per_frame_[f];
}

// Every map is addressed by the beat's index in raster order (all continuous): x and y only for a mismatch.
void Scoreboard::onOutput(long long cycle, int frame, long long index, std::uint16_t data, bool invalid) {
  const std::size_t f = static_cast<std::size_t>(frame);
  const std::size_t k = static_cast<std::size_t>(index);
  const FrameMaps& m = maps_[f];
  ++received_;
  ++received_per_frame_[f];
  m.cycles[k] = cycle;
  m.valid[k] = invalid ? 0 : 255;
  m.value[k] = static_cast<short>(invalid ? 0 : data);

  if (invalid && data != 0 && dirty_invalid_++ == 0) first_dirty_cycle_ = cycle;
  const bool expect_valid = m.expected_valid.ptr<std::uint8_t>()[k] != 0;
  const int expected = expect_valid ? m.expected_value.ptr<short>()[k] : -1;
  const int got = invalid ? -1 : static_cast<int>(data);
  if (expect_valid != !invalid) {
    ++validity_mismatches_;
  } else if (expect_valid && expected != got) {
    ++value_mismatches_;
  } else {
    return;
  }
  const int x = static_cast<int>(index % m.width);
  const int y = static_cast<int>(index / m.width);
  if (first_.size() < kKeptMismatches) first_.push_back({frame, x, y, expected, got, cycle});
}

}  // namespace tb
