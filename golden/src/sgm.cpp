// Golden semi-global matching, each stage of the definition in stereo/sad_config.hpp as its own function (see
// golden/sgm.hpp). The D costs of a pixel are contiguous, so the recursion's inner loop over d runs over adjacent
// int32 values, which the compiler vectorises.
#include "golden/sgm.hpp"

#include <algorithm>

#include "golden/census.hpp"
#include "golden/sad.hpp"

namespace golden::sgm {

namespace {

// The valid region V as index ranges: rows [row0, row1), columns [col0, col1) (empty when row0 >= row1 or
// col0 >= col1).
struct Region {
  int row0, row1, col0, col1;
  explicit Region(const CostVolume& v, const stereo::SadConfig& config)
      : row0(config.firstValidRow()),
        row1(v.rows - config.margin()),
        col0(config.firstValidColumn()),
        col1(v.cols - config.margin()) {}
  bool contains(int y, int x) const { return y >= row0 && y < row1 && x >= col0 && x < col1; }
};

int pathIndex(unsigned path) {
  for (int i = 0; i < stereo::sgm_path::kCount; ++i)
    if (stereo::sgm_path::kOrder[i] == path) return i;
  CV_Error(cv::Error::StsBadArg, "golden::sgm::pathCost: not a single SGM path bit");
}

// One step of the recursion at pixel p from its predecessor q on the path:
//   out[d] = c[d] + min(prev[d], prev[d - 1] + P1, prev[d + 1] + P1, M + P2) - M,  M = min over k of prev[k],
// the d - 1 term left out at d = 0 and the d + 1 term at d = D - 1. The two ends are written out so that the loop
// over the inner disparities has no branch.
void pathStep(const std::int32_t* c, const std::int32_t* prev, int disparities, std::int32_t p1, std::int32_t p2,
              std::int32_t* out) {
  const std::int32_t m = *std::min_element(prev, prev + disparities);
  const std::int32_t jump = m + p2;
  const int last = disparities - 1;
  if (last == 0) {
    out[0] = c[0] + std::min(prev[0], jump) - m;
    return;
  }
  out[0] = c[0] + std::min({prev[0], prev[1] + p1, jump}) - m;
  for (int d = 1; d < last; ++d) out[d] = c[d] + std::min({prev[d], prev[d - 1] + p1, prev[d + 1] + p1, jump}) - m;
  out[last] = c[last] + std::min({prev[last], prev[last - 1] + p1, jump}) - m;
}

}  // namespace

CostVolume::CostVolume(int rows_, int cols_, int disparities_)
    : rows(rows_),
      cols(cols_),
      disparities(disparities_),
      data(static_cast<std::size_t>(rows_) * cols_ * disparities_, 0) {}

CostVolume costVolume(const cv::Mat1b& left, const cv::Mat1b& right, const stereo::SadConfig& config) {
  CV_Assert(left.size() == right.size());
  CostVolume volume(left.rows, left.cols, config.disparities);
  const Region v(volume, config);
  CensusImage census_left, census_right;
  if (config.census()) {
    census_left = censusTransform(left, config.census_window);
    census_right = censusTransform(right, config.census_window);
  }
  cv::Mat1w difference;
  cv::Mat1i column_sum, window_cost;
  for (int d = 0; d < config.disparities; ++d) {
    if (config.census())
      hammingDistance(census_left, census_right, d, difference);
    else
      absoluteDifference(left, right, d, difference);
    windowSum(difference, config.window, window_cost, column_sum);
    for (int y = v.row0; y < v.row1; ++y) {
      const int* c = window_cost[y];
      for (int x = v.col0; x < v.col1; ++x) volume(y, x, d) = c[x];
    }
  }
  return volume;
}

CostVolume pathCost(const CostVolume& cost, const stereo::SadConfig& config, unsigned path) {
  const int i = pathIndex(path);
  const int dx = stereo::sgm_path::kDx[i], dy = stereo::sgm_path::kDy[i];
  CostVolume l(cost.rows, cost.cols, cost.disparities);
  const Region v(cost, config);
  const int n = cost.disparities;
  // Raster order: q = p + (dx, dy) with dy = -1, or dy = 0 and dx = -1, always comes before p.
  for (int y = v.row0; y < v.row1; ++y)
    for (int x = v.col0; x < v.col1; ++x) {
      const std::int32_t* c = cost.at(y, x);
      std::int32_t* out = l.at(y, x);
      if (v.contains(y + dy, x + dx))
        pathStep(c, l.at(y + dy, x + dx), n, config.sgm_p1, config.sgm_p2, out);
      else
        std::copy(c, c + n, out);
    }
  return l;
}

CostVolume aggregate(const CostVolume& cost, const stereo::SadConfig& config) {
  CostVolume sum(cost.rows, cost.cols, cost.disparities);
  for (unsigned path : stereo::sgm_path::kOrder) {
    if (!config.sgmPath(path)) continue;
    const CostVolume l = pathCost(cost, config, path);
    for (std::size_t k = 0; k < sum.data.size(); ++k) sum.data[k] += l.data[k];
  }
  return sum;
}

void slice(const CostVolume& volume, int d, cv::Mat1i& out) {
  CV_Assert(d >= 0 && d < volume.disparities);
  out.create(volume.rows, volume.cols);
  for (int y = 0; y < volume.rows; ++y) {
    int* o = out[y];
    for (int x = 0; x < volume.cols; ++x) o[x] = volume(y, x, d);
  }
}

}  // namespace golden::sgm
