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
}

void Scoreboard::abandon(int frame) {
  const std::size_t f = static_cast<std::size_t>(frame);
  if (abandoned_[f]) return;
  abandoned_[f] = true;
  total_ -= static_cast<long long>(expected_[f].value.total()) - received_per_frame_[f];
}

void Scoreboard::onOutput(long long cycle, int frame, long long index, std::uint16_t data, bool invalid) {
  const stereo::DisparityMap& e = expected_[static_cast<std::size_t>(frame)];
  const int width = e.value.cols;
  const int x = static_cast<int>(index % width);
  const int y = static_cast<int>(index / width);
  ++received_;
  ++received_per_frame_[static_cast<std::size_t>(frame)];
  cycles_[static_cast<std::size_t>(frame)][static_cast<std::size_t>(index)] = cycle;
  stereo::DisparityMap& out = outputs_[static_cast<std::size_t>(frame)];
  out.valid(y, x) = invalid ? 0 : 255;
  out.value(y, x) = static_cast<short>(invalid ? 0 : data);

  if (invalid && data != 0 && dirty_invalid_++ == 0) first_dirty_cycle_ = cycle;
  const bool expect_valid = e.valid(y, x) != 0;
  const int expected = expect_valid ? e.value(y, x) : -1;
  const int got = invalid ? -1 : static_cast<int>(data);
  if (expect_valid != !invalid) {
    ++validity_mismatches_;
  } else if (expect_valid && expected != got) {
    ++value_mismatches_;
  } else {
    return;
  }
  if (first_.size() < kKeptMismatches) first_.push_back({frame, x, y, expected, got, cycle});
}

}  // namespace tb
