// Golden block matcher: each stage of the definition in stereo/sad_config.hpp as its own function, written to
// be read against that definition rather than to be fast. Knows OpenCV containers only; no SystemC, nothing
// from rtl_model/.
#include "golden/sad.hpp"

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "golden/census.hpp"
#include "golden/consistency.hpp"
#include "golden/sgm.hpp"
#include "stereo/errors.hpp"

namespace golden {

void absoluteDifference(const cv::Mat1b& left, const cv::Mat1b& right, int d, cv::Mat1w& out) {
  CV_Assert(left.size() == right.size() && d >= 0);
  out.create(left.size());
  for (int y = 0; y < left.rows; ++y) {
    const uchar* l = left[y];
    const uchar* r = right[y];
    ushort* o = out[y];
    const int first = std::min(d, left.cols);
    std::fill(o, o + first, ushort{0});
    for (int x = first; x < left.cols; ++x) o[x] = static_cast<ushort>(std::abs(int{l[x]} - int{r[x - d]}));
  }
}

cv::Mat1w absoluteDifference(const cv::Mat1b& left, const cv::Mat1b& right, int d) {
  cv::Mat1w out;
  absoluteDifference(left, right, d, out);
  return out;
}

void windowSum(const cv::Mat1w& cost, int window, cv::Mat1i& out, cv::Mat1i& column_sum) {
  CV_Assert(window > 0 && window % 2 == 1);
  const int r = window / 2;
  const int rows = cost.rows;
  const int cols = cost.cols;
  out.create(cost.size());
  if (rows < window || cols < window) {
    out.setTo(0);
    return;
  }

  // Separable box sum. First, for each row whose window fits vertically, the sum of each column over rows
  // [y - r, y + r]; a running sum moves it down one row at a time (add the row entering, drop the row leaving).
  // Rows of column_sum outside [r, rows - r) are not used.
  column_sum.create(cost.size());
  for (int x = 0; x < cols; ++x) column_sum(r, x) = 0;
  for (int j = 0; j < window; ++j)
    for (int x = 0; x < cols; ++x) column_sum(r, x) += cost(j, x);
  for (int y = r + 1; y < rows - r; ++y)
    for (int x = 0; x < cols; ++x) column_sum(y, x) = column_sum(y - 1, x) + cost(y + r, x) - cost(y - r - 1, x);

  // Then the same along each row over columns [x - r, x + r]; everything whose window leaves the image is 0.
  for (int y = 0; y < rows; ++y) {
    int* o = out[y];
    if (y < r || y >= rows - r) {
      std::fill(o, o + cols, 0);
      continue;
    }
    const int* c = column_sum[y];
    std::fill(o, o + r, 0);
    std::fill(o + cols - r, o + cols, 0);
    int sum = 0;
    for (int i = 0; i < window; ++i) sum += c[i];
    o[r] = sum;
    for (int x = r + 1; x < cols - r; ++x) {
      sum += c[x + r] - c[x - r - 1];
      o[x] = sum;
    }
  }
}

cv::Mat1i windowSum(const cv::Mat1w& cost, int window) {
  cv::Mat1i out, column_sum;
  windowSum(cost, window, out, column_sum);
  return out;
}

cv::Mat1b validRegion(cv::Size size, const stereo::SadConfig& config) {
  const int m = config.margin();
  cv::Mat1b valid(size, 0);
  const int first_row = m, end_row = size.height - m;
  const int first_col = config.firstValidColumn(), end_col = size.width - m;
  if (first_row < end_row && first_col < end_col)
    valid(cv::Range(first_row, end_row), cv::Range(first_col, end_col)).setTo(255);
  return valid;
}

Winner::Winner(cv::Size size) : cost(size, INT_MAX), disparity(size, 0) {}

void winnerTakeAll(const cv::Mat1i& cost, int d, Winner& winner) {
  CV_Assert(cost.size() == winner.cost.size());
  for (int y = 0; y < cost.rows; ++y) {
    const int* c = cost[y];
    int* best = winner.cost[y];
    short* best_d = winner.disparity[y];
    for (int x = 0; x < cost.cols; ++x) {
      // <=: a later (larger) disparity with an equal cost wins the tie.
      if (c[x] <= best[x]) {
        best[x] = c[x];
        best_d[x] = static_cast<short>(d);
      }
    }
  }
}

MatchResult match(const cv::Mat1b& left, const cv::Mat1b& right, const stereo::SadConfig& config) {
  if (left.empty() || right.empty()) throw stereo::InputError("golden::match: an input image is empty");
  if (left.size() != right.size())
    throw stereo::InputError("golden::match: left image is " + std::to_string(left.cols) + "x" +
                             std::to_string(left.rows) + " but right image is " + std::to_string(right.cols) +
                             "x" + std::to_string(right.rows));
  config.validateFrame(left.cols, left.rows);

  MatchResult result;
  const cv::Mat1b valid = validRegion(left.size(), config);
  result.region_pixels = cv::countNonZero(valid);

  Winner winner(left.size());
  std::optional<RightWinner> right_winner;
  if (config.lrCheck()) right_winner.emplace(left.size());
  if (config.sgm()) {
    // Semi-global matching: the aggregated cost S of each disparity takes the window cost's place (golden/sgm.hpp).
    // Two statements, so that C is freed before S is sliced: at most two volumes are alive at a time.
    std::vector<cv::Mat1i> cost;
    {
      const sgm::CostVolume aggregated = sgm::aggregate(sgm::costVolume(left, right, config), config);
      cost = sgm::slices(aggregated);
    }
    for (int d = 0; d < config.disparities; ++d) {
      winnerTakeAll(cost[d], d, winner);
      if (right_winner) rightWinnerTakeAll(cost[d], d, valid, *right_winner);
    }
  } else {
    // The census vectors of both images are computed once; the frame-sized images of a disparity are allocated
    // once and rewritten for each disparity.
    CensusImage census_left, census_right;
    if (config.census()) {
      census_left = censusTransform(left, config.census_window);
      census_right = censusTransform(right, config.census_window);
    }
    cv::Mat1w difference;
    cv::Mat1i column_sum, window_sum;
    for (int d = 0; d < config.disparities; ++d) {
      if (config.census())
        hammingDistance(census_left, census_right, d, difference);
      else
        absoluteDifference(left, right, d, difference);
      windowSum(difference, config.window, window_sum, column_sum);
      winnerTakeAll(window_sum, d, winner);
      if (right_winner) rightWinnerTakeAll(window_sum, d, valid, *right_winner);
    }
  }

  stereo::DisparityMap& map = result.map;
  map.frac_bits = 0;
  map.valid = valid.clone();
  map.value = cv::Mat1s(left.size(), 0);
  winner.disparity.copyTo(map.value, map.valid);
  if (right_winner) result.lr_rejected = leftRightCheck(map, *right_winner, config.lr_check);
  if (config.medianFilter()) map = median3x3(map);
  if (config.holeFill()) holeFill(map, config);
  return result;
}

stereo::DisparityMap computeSad(const cv::Mat1b& left, const cv::Mat1b& right, const stereo::SadConfig& config) {
  return match(left, right, config).map;
}

}  // namespace golden
