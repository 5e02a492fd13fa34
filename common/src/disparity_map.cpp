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

long long DisparityMap::mismatches(const DisparityMap& a, const DisparityMap& b, long long* validity_mismatches) {
  checkShape(a, "DisparityMap::mismatches");
  checkShape(b, "DisparityMap::mismatches");
  if (a.value.size() != b.value.size()) throw std::invalid_argument("DisparityMap::mismatches: maps differ in size");
  // Values are compared exactly in the finer of the two fixed-point formats, so maps with different
  // frac_bits (plain SAD against StereoBM's 1/16 px) compare by disparity, not by raw code.
  const int frac = std::max(a.frac_bits, b.frac_bits);
  const int shift_a = frac - a.frac_bits;
  const int shift_b = frac - b.frac_bits;
  long long total = 0;
  long long validity = 0;
  for (int y = 0; y < a.value.rows; ++y) {
    for (int x = 0; x < a.value.cols; ++x) {
      const bool va = a.valid(y, x) != 0;
      const bool vb = b.valid(y, x) != 0;
      if (va != vb) {
        ++validity;
        ++total;
      } else if (va && static_cast<long long>(a.value(y, x)) * (1LL << shift_a) !=
                           static_cast<long long>(b.value(y, x)) * (1LL << shift_b)) {
        ++total;
      }
    }
  }
  if (validity_mismatches) *validity_mismatches = validity;
  return total;
}

}  // namespace stereo
