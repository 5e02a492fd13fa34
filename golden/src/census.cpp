// Golden census transform and Hamming cost, written to be read against the definition in golden/census.hpp.
#include "golden/census.hpp"

#include <algorithm>

namespace golden {

CensusImage censusTransform(const cv::Mat1b& image, int window) {
  CV_Assert(window >= stereo::SadConfig::kMinCensusWindow && window <= stereo::SadConfig::kMaxCensusWindow &&
            window % 2 == 1);
  const int k = window / 2;
  CensusImage census;
  census.rows = image.rows;
  census.cols = image.cols;
  census.bits = window * window - 1;
  census.vectors.assign(static_cast<std::size_t>(image.rows) * image.cols, CensusVector());
  for (int y = k; y < image.rows - k; ++y)
    for (int x = k; x < image.cols - k; ++x) {
      const uchar centre = image(y, x);
      CensusVector& v = census.at(y, x);
      int bit = 0;
      for (int dy = -k; dy <= k; ++dy)
        for (int dx = -k; dx <= k; ++dx) {
          if (dy == 0 && dx == 0) continue;  // the centre has no bit
          v[bit++] = image(y + dy, x + dx) < centre;
        }
    }
  return census;
}

// Two builds of this function, chosen when the program starts: one for CPUs with the POPCNT instruction, which
// std::bitset::count then compiles to, and one for any x86-64 (a libgcc call per 64-bit word, which took half of
// this stage's time in a profile; docs/performance.md). The result is the same; only the speed differs.
#if defined(__GNUC__) && defined(__x86_64__) && defined(__ELF__)
__attribute__((target_clones("popcnt", "default")))
#endif
void hammingDistance(const CensusImage& left, const CensusImage& right, int d, cv::Mat1w& out) {
  CV_Assert(left.rows == right.rows && left.cols == right.cols && d >= 0);
  out.create(left.rows, left.cols);
  for (int y = 0; y < left.rows; ++y) {
    ushort* o = out[y];
    const int first = std::min(d, left.cols);
    std::fill(o, o + first, ushort{0});
    for (int x = first; x < left.cols; ++x)
      o[x] = static_cast<ushort>((left.at(y, x) ^ right.at(y, x - d)).count());
  }
}

cv::Mat1w hammingDistance(const CensusImage& left, const CensusImage& right, int d) {
  cv::Mat1w out;
  hammingDistance(left, right, d, out);
  return out;
}

}  // namespace golden
