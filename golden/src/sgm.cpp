// Golden semi-global matching, each stage of the definition in stereo/sad_config.hpp as its own function (see
// golden/sgm.hpp). The D costs of a pixel are contiguous, so the recursion's inner loop over d runs over adjacent
// int32 values, which the compiler vectorises; aggregate walks all paths in one pass, keeping two rows per path.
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
  Region(int rows, int cols, const stereo::SadConfig& config)
      : row0(config.firstValidRow()),
        row1(rows - config.margin()),
        col0(config.firstValidColumn()),
        col1(cols - config.margin()) {}
  bool contains(int y, int x) const { return y >= row0 && y < row1 && x >= col0 && x < col1; }
  int width() const { return std::max(0, col1 - col0); }
};

int pathIndex(unsigned path) {
  for (int i = 0; i < stereo::sgm_path::kCount; ++i)
    if (stereo::sgm_path::kOrder[i] == path) return i;
  CV_Error(cv::Error::StsBadArg, "golden::sgm::pathCost: not a single SGM path bit");
}

// One step of the recursion at pixel p from its predecessor q on the path:
//   out[d] = c[d] + min(prev[d], prev[d - 1] + P1, prev[d + 1] + P1, M + P2) - M,  M = min over k of prev[k],
// the d - 1 term left out at d = 0 and the d + 1 term at d = D - 1. The two ends are written out so that the loop
// over the inner disparities has no branch. Two builds, chosen when the program starts: with AVX2 (eight int32
// minima per instruction) and for any x86-64 (SSE2 has no int32 minimum); the result is the same.
#if defined(__GNUC__) && defined(__x86_64__) && defined(__ELF__)
__attribute__((target_clones("avx2", "default")))
#endif
void pathStep(const std::int32_t* c, const std::int32_t* prev, int disparities, std::int32_t p1, std::int32_t p2,
              std::int32_t* out) {
  std::int32_t m = prev[0];
  for (int d = 1; d < disparities; ++d) m = std::min(m, prev[d]);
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

// L_r of one path, walked over V in raster order: it keeps the current and the previous row of V (D costs per
// column), which is all the recursion reads, since q is the pixel to the left or one of three in the row above.
class PathWalker {
 public:
  PathWalker(const Region& v, int disparities, unsigned path, const stereo::SadConfig& config)
      : v_(v),
        d_(disparities),
        dx_(stereo::sgm_path::kDx[pathIndex(path)]),
        dy_(stereo::sgm_path::kDy[pathIndex(path)]),
        p1_(config.sgm_p1),
        p2_(config.sgm_p2),
        previous_(static_cast<std::size_t>(v.width()) * disparities),
        current_(previous_.size()) {}

  // L_r(x, y) from C(x, y) = c; every pixel of V must come, in raster order. The result stays valid until the
  // walker has moved two rows on.
  const std::int32_t* next(int y, int x, const std::int32_t* c) {
    if (x == v_.col0 && y != v_.row0) previous_.swap(current_);
    std::int32_t* out = column(current_, x);
    const int qy = y + dy_, qx = x + dx_;
    if (v_.contains(qy, qx))
      pathStep(c, column(qy == y ? current_ : previous_, qx), d_, p1_, p2_, out);
    else
      std::copy(c, c + d_, out);  // q outside V: L_r = C
    return out;
  }

 private:
  std::int32_t* column(std::vector<std::int32_t>& row, int x) {
    return row.data() + static_cast<std::size_t>(x - v_.col0) * d_;
  }

  Region v_;
  int d_, dx_, dy_;
  std::int32_t p1_, p2_;
  std::vector<std::int32_t> previous_, current_;
};

// Disparities whose window-cost images costVolume keeps at once: 16 int32 costs fill one 64-byte cache line, so
// each pixel's line of the volume is written whole in one go.
constexpr int kDisparityBlock = 16;

}  // namespace

CostVolume::CostVolume(int rows_, int cols_, int disparities_)
    : rows(rows_),
      cols(cols_),
      disparities(disparities_),
      data(static_cast<std::size_t>(rows_) * cols_ * disparities_, 0) {}

CostVolume costVolume(const cv::Mat1b& left, const cv::Mat1b& right, const stereo::SadConfig& config) {
  CV_Assert(left.size() == right.size());
  CostVolume volume(left.rows, left.cols, config.disparities);
  const Region v(left.rows, left.cols, config);
  CensusImage census_left, census_right;
  if (config.census()) {
    census_left = censusTransform(left, config.census_window);
    census_right = censusTransform(right, config.census_window);
  }
  cv::Mat1w difference;
  cv::Mat1i column_sum;
  std::vector<cv::Mat1i> block(kDisparityBlock);
  for (int d0 = 0; d0 < config.disparities; d0 += kDisparityBlock) {
    const int n = std::min(kDisparityBlock, config.disparities - d0);
    for (int k = 0; k < n; ++k) {
      if (config.census())
        hammingDistance(census_left, census_right, d0 + k, difference);
      else
        absoluteDifference(left, right, d0 + k, difference);
      windowSum(difference, config.window, block[k], column_sum);
    }
    for (int y = v.row0; y < v.row1; ++y)
      for (int x = v.col0; x < v.col1; ++x) {
        std::int32_t* c = volume.at(y, x) + d0;
        for (int k = 0; k < n; ++k) c[k] = block[k](y, x);
      }
  }
  return volume;
}

CostVolume pathCost(const CostVolume& cost, const stereo::SadConfig& config, unsigned path) {
  CostVolume l(cost.rows, cost.cols, cost.disparities);
  const Region v(cost.rows, cost.cols, config);
  PathWalker walker(v, cost.disparities, path, config);
  for (int y = v.row0; y < v.row1; ++y)
    for (int x = v.col0; x < v.col1; ++x) {
      const std::int32_t* out = walker.next(y, x, cost.at(y, x));
      std::copy(out, out + cost.disparities, l.at(y, x));
    }
  return l;
}

CostVolume aggregate(const CostVolume& cost, const stereo::SadConfig& config) {
  CostVolume sum(cost.rows, cost.cols, cost.disparities);
  const Region v(cost.rows, cost.cols, config);
  std::vector<PathWalker> walkers;
  for (unsigned path : stereo::sgm_path::kOrder)
    if (config.sgmPath(path)) walkers.emplace_back(v, cost.disparities, path, config);
  // All paths in one raster pass: each pixel's C is read once and its S written once.
  const int n = cost.disparities;
  for (int y = v.row0; y < v.row1; ++y)
    for (int x = v.col0; x < v.col1; ++x) {
      const std::int32_t* c = cost.at(y, x);
      std::int32_t* s = sum.at(y, x);
      for (PathWalker& walker : walkers) {
        const std::int32_t* l = walker.next(y, x, c);
        for (int d = 0; d < n; ++d) s[d] += l[d];
      }
    }
  return sum;
}

std::vector<cv::Mat1i> slices(const CostVolume& volume) {
  std::vector<cv::Mat1i> out(static_cast<std::size_t>(volume.disparities));
  for (cv::Mat1i& image : out) image.create(volume.rows, volume.cols);
  for (int y = 0; y < volume.rows; ++y)
    for (int x = 0; x < volume.cols; ++x) {
      const std::int32_t* costs = volume.at(y, x);
      for (int d = 0; d < volume.disparities; ++d) out[d](y, x) = costs[d];
    }
  return out;
}

}  // namespace golden::sgm
