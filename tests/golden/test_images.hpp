// Synthetic stereo pairs for the golden-model tests: random texture, and pairs whose true disparity is known
// because the right view is the left view shifted.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

namespace golden_test {

// Uniform random grey values in [0, levels); few levels give many equal costs, and so many ties.
inline cv::Mat1b randomImage(cv::Size size, std::uint64_t seed, int levels = 256) {
  cv::RNG rng(seed);
  cv::Mat1b image(size);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) image(y, x) = static_cast<uchar>(rng.uniform(0, levels));
  return image;
}

struct Pair {
  cv::Mat1b left, right;
};

// Right view = left view moved k pixels: R(x, y) = L(x + k, y), so left pixel x matches right pixel x - k.
// The k right-most columns of R have no left pixel and get fresh random texture.
inline Pair shiftedPair(cv::Size size, int k, std::uint64_t seed) {
  Pair p;
  p.left = randomImage(size, seed);
  p.right = randomImage(size, seed + 1);
  if (k < size.width)
    p.left.colRange(k, size.width).copyTo(p.right.colRange(0, size.width - k));
  return p;
}

// Texture repeating every `period` columns (random within a period), and its view moved by k: every disparity
// congruent to k modulo the period costs exactly 0.
inline Pair periodicPair(cv::Size size, int period, int k, std::uint64_t seed) {
  const cv::Mat1b tile = randomImage(cv::Size(period, size.height), seed);
  Pair p{cv::Mat1b(size), cv::Mat1b(size)};
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) {
      p.left(y, x) = tile(y, x % period);
      p.right(y, x) = tile(y, (x + k) % period);
    }
  return p;
}

}  // namespace golden_test
