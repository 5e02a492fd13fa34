// DisparityMap conversions and comparison: the float view every writer and metric uses, and the pixel count
// by which the bit-exactness checks compare two producers.
#include "stereo/disparity_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace stereo {

namespace {

// Value and validity planes must describe the same pixels; a mismatch is a programming error, not bad input.
void checkShape(const DisparityMap& map, const char* what) {
  if (map.value.size() != map.valid.size())
    throw std::invalid_argument(std::string(what) + ": value and valid planes differ in size");
  if (map.frac_bits < 0 || map.frac_bits > 15)
    throw std::invalid_argument(std::string(what) + ": frac_bits must be in 0..15");
}

}  // namespace

cv::Mat1f DisparityMap::toFloat() const {
  checkShape(*this, "DisparityMap::toFloat");
  cv::Mat1f out(value.size());
  const float inf = std::numeric_limits<float>::infinity();
  for (int y = 0; y < value.rows; ++y) {
    const short* v = value[y];
    const unsigned char* ok = valid[y];
    float* o = out[y];
    for (int x = 0; x < value.cols; ++x) o[x] = ok[x] ? std::ldexp(static_cast<float>(v[x]), -frac_bits) : inf;
  }
  return out;
}

namespace {

// Calls differ(y, x, validity_differs) for every pixel whose value or validity differs between a and b. Values are
// compared exactly in the finer of the two fixed-point formats, so maps with different frac_bits (plain SAD against
// StereoBM's 1/16 px) compare by disparity, not by raw code.
template <typename Visit>
void visitDifferences(const DisparityMap& a, const DisparityMap& b, const char* what, Visit differ) {
  checkShape(a, what);
  checkShape(b, what);
  if (a.value.size() != b.value.size()) throw std::invalid_argument(std::string(what) + ": maps differ in size");
  const int frac = std::max(a.frac_bits, b.frac_bits);
  const int shift_a = frac - a.frac_bits;
  const int shift_b = frac - b.frac_bits;
  for (int y = 0; y < a.value.rows; ++y) {
    for (int x = 0; x < a.value.cols; ++x) {
      const bool va = a.valid(y, x) != 0;
      const bool vb = b.valid(y, x) != 0;
      if (va != vb)
        differ(y, x, true);
      else if (va && static_cast<long long>(a.value(y, x)) * (1LL << shift_a) !=
                         static_cast<long long>(b.value(y, x)) * (1LL << shift_b))
        differ(y, x, false);
    }
  }
}

}  // namespace

long long DisparityMap::mismatches(const DisparityMap& a, const DisparityMap& b, long long* validity_mismatches) {
  long long total = 0;
  long long validity = 0;
  visitDifferences(a, b, "DisparityMap::mismatches", [&](int, int, bool validity_differs) {
    ++total;
    if (validity_differs) ++validity;
  });
  if (validity_mismatches) *validity_mismatches = validity;
  return total;
}

cv::Mat1b DisparityMap::differences(const DisparityMap& a, const DisparityMap& b) {
  cv::Mat1b out(a.value.size(), 0);
  visitDifferences(a, b, "DisparityMap::differences", [&](int y, int x, bool) { out(y, x) = 255; });
  return out;
}

}  // namespace stereo
