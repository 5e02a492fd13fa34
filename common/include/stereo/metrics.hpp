// Middlebury-style accuracy of a disparity estimate against ground truth, over a chosen region.
#pragma once

#include <optional>

#include <opencv2/core.hpp>

#include "stereo/disparity_map.hpp"
#include "stereo/ground_truth.hpp"

namespace stereo {

struct Metrics {
  long long region_pixels = 0;     // ground-truth pixels inside the region
  long long evaluated_pixels = 0;  // of those, pixels where the estimate is valid
  double coverage = 0.0;           // evaluated_pixels / region_pixels
  // Fractions of evaluated pixels with |estimate - truth| > threshold (Middlebury's "bad" at 0.5 / 1 / 2 / 4 px).
  double bad05 = 0.0, bad1 = 0.0, bad2 = 0.0, bad4 = 0.0;
  double bad3 = 0.0;  // > 3 px (KITTI's usual threshold)
  // KITTI's D1 outliers: |estimate - truth| > 3 px and > 5 % of the true disparity. Over evaluated pixels like
  // the others (KITTI's devkit first fills pixels without an estimate; coverage says how many there were).
  double d1 = 0.0;
  double avg_err = 0.0;  // mean absolute error over evaluated pixels, pixels
  double rms = 0.0;      // root mean square error over evaluated pixels, pixels
};

// estimate: disparity in pixels; estimate_valid: 255 where the estimate holds a value (a non-finite estimate
// counts as no value).
// region: 255 = count this pixel (empty Mat = every known ground-truth pixel). Sizes must match (InputError).
Metrics evaluate(const cv::Mat1f& estimate, const cv::Mat1b& estimate_valid, const GroundTruth& truth,
                 const cv::Mat1b& region = cv::Mat1b());

// The scores of one disparity map: over every ground-truth pixel and, when a mask is given, over the mask too.
struct Scores {
  Metrics all;
  std::optional<Metrics> masked;
};
Scores score(const DisparityMap& map, const GroundTruth& truth, const cv::Mat1b& mask = cv::Mat1b());

}  // namespace stereo
