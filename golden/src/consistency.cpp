// Golden left-right check and 3 x 3 median, written to be read against the definitions in golden/consistency.hpp.
#include "golden/consistency.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <cstdlib>

namespace golden {

RightWinner::RightWinner(cv::Size size) : cost(size, INT_MAX), disparity(size, 0), exists(size, 0) {}

void rightWinnerTakeAll(const cv::Mat1i& cost, int d, const cv::Mat1b& valid, RightWinner& winner) {
  CV_Assert(cost.size() == winner.cost.size() && valid.size() == cost.size() && d >= 0);
  for (int y = 0; y < cost.rows; ++y) {
    const int* c = cost[y];
    const uchar* v = valid[y];
    int* best = winner.cost[y];
    short* best_d = winner.disparity[y];
    uchar* exists = winner.exists[y];
    for (int xr = 0; xr + d < cost.cols; ++xr) {
      const int x = xr + d;  // the left pixel that right pixel xr would match at disparity d
      if (v[x] == 0) continue;
      if (c[x] <= best[xr]) {  // <=: the larger disparity wins a tie
        best[xr] = c[x];
        best_d[xr] = static_cast<short>(d);
        exists[xr] = 255;
      }
    }
  }
}

long long leftRightCheck(stereo::DisparityMap& map, const RightWinner& right, int max_difference) {
  CV_Assert(map.frac_bits == 0 && max_difference >= 0 && map.value.size() == right.disparity.size());
  long long rejected = 0;
  for (int y = 0; y < map.value.rows; ++y)
    for (int x = 0; x < map.value.cols; ++x) {
      if (map.valid(y, x) == 0) continue;
      const int d_left = map.value(y, x);
      const int xr = x - d_left;
      const bool consistent =
          xr >= 0 && right.exists(y, xr) != 0 && std::abs(right.disparity(y, xr) - d_left) <= max_difference;
      if (!consistent) {
        map.valid(y, x) = 0;
        map.value(y, x) = 0;
        ++rejected;
      }
    }
  return rejected;
}

stereo::DisparityMap median3x3(const stereo::DisparityMap& map) {
  stereo::DisparityMap out;
  out.frac_bits = map.frac_bits;
  out.valid = map.valid.clone();
  out.value = map.value.clone();
  for (int y = 1; y + 1 < map.value.rows; ++y)
    for (int x = 1; x + 1 < map.value.cols; ++x) {
      std::array<short, 9> window{};
      bool all_valid = true;
      int n = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          all_valid = all_valid && map.valid(y + dy, x + dx) != 0;
          window[n++] = map.value(y + dy, x + dx);
        }
      if (!all_valid) continue;  // includes the pixel itself: an invalid pixel stays as it is
      std::nth_element(window.begin(), window.begin() + 4, window.end());
      out.value(y, x) = window[4];
    }
  return out;
}

long long holeFill(stereo::DisparityMap& map, const stereo::SadConfig& config) {
  const int rows = map.value.rows, cols = map.value.cols;
  const int m = config.margin(), x0 = config.firstValidColumn();
  long long filled = 0;
  for (int y = m; y < rows - m; ++y)
    for (int x = std::max(x0 + 1, 1); x < cols; ++x)
      if (map.valid(y, x) == 0 && map.valid(y, x - 1) != 0) {
        map.value(y, x) = map.value(y, x - 1);
        map.valid(y, x) = 255;
        ++filled;
      }
  for (int y = std::max(rows - m, 1); y < rows; ++y)
    for (int x = std::max(x0, 0); x < cols; ++x) {
      if (map.valid(y, x) == 0 && map.valid(y - 1, x) != 0) ++filled;
      map.value(y, x) = map.value(y - 1, x);
      map.valid(y, x) = map.valid(y - 1, x);
    }
  return filled;
}

}  // namespace golden
