// Middlebury's accuracy measures: bad-pixel fractions at 0.5/1/2/4 px, mean absolute and RMS error, over the
// pixels of a region that have ground truth and an estimate; coverage tells how many of them had an estimate.
#include "stereo/metrics.hpp"

#include <cmath>
#include <string>

#include "stereo/errors.hpp"

namespace stereo {

namespace {

std::string sizeText(const cv::Size& s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

void requireSize(const cv::Size& expected, const cv::Size& actual, const char* what) {
  if (actual != expected)
    throw InputError(std::string("evaluate: ") + what + " is " + sizeText(actual) + ", the estimate is " +
                     sizeText(expected));
}

}  // namespace

Metrics evaluate(const cv::Mat1f& estimate, const cv::Mat1b& estimate_valid, const GroundTruth& truth,
                 const cv::Mat1b& region) {
  const cv::Size size = estimate.size();
  requireSize(size, estimate_valid.size(), "the validity mask");
  requireSize(size, truth.disparity.size(), "the ground truth");
  requireSize(size, truth.known.size(), "the ground-truth known mask");
  const bool whole_image = region.empty();
  if (!whole_image) requireSize(size, region.size(), "the region mask");

  Metrics m;
  long long bad05 = 0, bad1 = 0, bad2 = 0, bad3 = 0, bad4 = 0, d1 = 0;
  double sum_abs = 0.0, sum_sq = 0.0;
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      if (!truth.known(y, x) || (!whole_image && !region(y, x))) continue;
      ++m.region_pixels;
      const float est = estimate(y, x);
      // A non-finite estimate is the "no value" convention (+inf), whatever the validity mask says.
      if (!estimate_valid(y, x) || !std::isfinite(est)) continue;
      ++m.evaluated_pixels;
      const double err = std::fabs(static_cast<double>(est) - truth.disparity(y, x));
      bad05 += err > 0.5;
      bad1 += err > 1.0;
      bad2 += err > 2.0;
      bad3 += err > 3.0;
      bad4 += err > 4.0;
      d1 += err > 3.0 && err > 0.05 * std::fabs(static_cast<double>(truth.disparity(y, x)));
      sum_abs += err;
      sum_sq += err * err;
    }
  }
  if (m.region_pixels > 0) m.coverage = static_cast<double>(m.evaluated_pixels) / m.region_pixels;
  if (m.evaluated_pixels > 0) {
    const double n = static_cast<double>(m.evaluated_pixels);
    m.bad05 = bad05 / n;
    m.bad1 = bad1 / n;
    m.bad2 = bad2 / n;
    m.bad3 = bad3 / n;
    m.bad4 = bad4 / n;
    m.d1 = d1 / n;
    m.avg_err = sum_abs / n;
    m.rms = std::sqrt(sum_sq / n);
  }
  return m;
}

Scores score(const DisparityMap& map, const GroundTruth& truth, const cv::Mat1b& mask) {
  const cv::Mat1f estimate = map.toFloat();
  Scores s;
  s.all = evaluate(estimate, map.valid, truth);
  if (!mask.empty()) s.masked = evaluate(estimate, map.valid, truth, mask);
  return s;
}

}  // namespace stereo
