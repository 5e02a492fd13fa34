// The sanity checks of stereo/sanity.hpp: cheap tests on the inputs and results that catch the usual mistakes
// (a wrong ground-truth scale, left and right swapped, too few disparities) before they become confident numbers.
#include "stereo/sanity.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <vector>

namespace stereo {

namespace {

std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%", 100.0 * fraction);
  return text;
}

std::string pixels(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f px", value);
  return text;
}

bool isPfm(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".pfm";
}

}  // namespace

void checkGroundTruthRange(const GroundTruth& truth, int disparities, int width, Warnings& warnings) {
  const long long known = cv::countNonZero(truth.known);
  if (known == 0) return;
  double largest = 0.0;
  cv::minMaxLoc(truth.disparity, nullptr, &largest, nullptr, nullptr, truth.known);
  if (largest >= width) {
    warnings.add("gt_beyond_width", "ground truth reaches " + pixels(largest) + ", beyond the image width " +
                                        std::to_string(width) + " px: check --gt-scale or left/right order");
    return;
  }
  // The matcher searches 0 .. D-1, so a truth up to D is still found within bad1's 1 px (Middlebury 2014's
  // fractional disparities reach 63.04 for ndisp 64); only what lies beyond D is out of its reach.
  const cv::Mat1b beyond = (truth.disparity > static_cast<double>(disparities)) & truth.known;
  const long long count = cv::countNonZero(beyond);
  if (count == 0) return;
  const int needed = 16 * static_cast<int>(std::ceil((std::floor(largest) + 1.0) / 16.0));
  warnings.add("gt_beyond_disparities",
               percent(static_cast<double>(count) / known) + " of the ground-truth pixels lie beyond " +
                   std::to_string(disparities) + " disparities (up to " + pixels(largest) +
                   "), more than 1 px past the largest searched, " + std::to_string(disparities - 1) +
                   ": --disparities " + std::to_string(needed) + " covers them");
}

void checkScaleForPfm(const std::string& gt_path, std::optional<double> given_scale, Warnings& warnings) {
  if (!given_scale || !isPfm(gt_path) || *given_scale == 1.0) return;
  char scale[32];
  std::snprintf(scale, sizeof scale, "%g", *given_scale);
  warnings.add("gt_scale_for_pfm", std::string("--gt-scale ") + scale + " given for the PFM ground truth '" + gt_path +
                                       "', whose values are already pixels (its disparities are divided by " + scale +
                                       ")");
}

void checkAccuracy(const Metrics& m, const std::string& what, Warnings& warnings) {
  if (m.evaluated_pixels == 0 || m.bad1 <= 0.9) return;
  warnings.add("mostly_bad", percent(m.bad1) + " of " + what +
                                 "'s pixels are bad (> 1 px): check --gt-scale or left/right order");
}

PairOrder estimatePairOrder(const cv::Mat1b& left, const cv::Mat1b& right, int max_shift) {
  PairOrder order;
  constexpr int kHalfWidth = 7, kHalfHeight = 3;  // 15 x 7 windows
  constexpr int kRows = 24, kColumns = 24;         // at most 576 windows
  const int w = left.cols, h = left.rows;
  max_shift = std::min(max_shift, (w - 2 * kHalfWidth - 1) / 3);
  if (max_shift < 2 || h < 2 * kHalfHeight + 1 || left.size() != right.size()) return order;
  const int x0 = max_shift + kHalfWidth, x1 = w - max_shift - kHalfWidth;  // windows at every shift stay inside
  const int y0 = kHalfHeight, y1 = h - kHalfHeight;
  std::vector<long> cost(static_cast<std::size_t>(2 * max_shift + 1));
  for (int r = 0; r < kRows; ++r) {
    const int y = y0 + (y1 - 1 - y0) * r / std::max(1, kRows - 1);
    for (int c = 0; c < kColumns; ++c) {
      const int x = x0 + (x1 - 1 - x0) * c / std::max(1, kColumns - 1);
      for (int s = -max_shift; s <= max_shift; ++s) {
        long sum = 0;
        for (int dy = -kHalfHeight; dy <= kHalfHeight; ++dy) {
          const unsigned char* l = left.ptr<unsigned char>(y + dy);
          const unsigned char* rr = right.ptr<unsigned char>(y + dy);
          for (int dx = -kHalfWidth; dx <= kHalfWidth; ++dx) sum += std::abs(l[x + dx] - rr[x + dx - s]);
        }
        cost[static_cast<std::size_t>(s + max_shift)] = sum;
      }
      const auto best = std::min_element(cost.begin(), cost.end());
      std::vector<long> sorted = cost;
      std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
      const long median = sorted[sorted.size() / 2];
      // Textureless or repetitive windows say nothing: the winner must stand out of the typical cost.
      if (median == 0 || *best * 2 > median) continue;
      const int shift = static_cast<int>(best - cost.begin()) - max_shift;
      order.positive += shift > 0;
      order.negative += shift < 0;
    }
  }
  return order;
}

void checkPairOrder(const cv::Mat1b& left, const cv::Mat1b& right, int max_shift, Warnings& warnings) {
  const PairOrder order = estimatePairOrder(left, right, max_shift);
  if (!order.swapped()) return;
  warnings.add("left_right_swapped", "left and right look swapped: " + std::to_string(order.negative) + " of " +
                                         std::to_string(order.negative + order.positive) +
                                         " textured windows match at negative disparities");
}

}  // namespace stereo
