// Sanity checks of a run's inputs and results, shared by stereo_tb and stereo_golden: each adds a warning
// (stereo/warnings.hpp) when the inputs are probably not what the user meant. None changes a result.
#pragma once

#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "stereo/ground_truth.hpp"
#include "stereo/metrics.hpp"
#include "stereo/warnings.hpp"

namespace stereo {

// Ground truth the matcher cannot reach: disparities >= D (id "gt_beyond_disparities", with the share of
// ground-truth pixels and the D that would cover them), or beyond the image width ("gt_beyond_width": the scale is
// wrong). width: the image's.
void checkGroundTruthRange(const GroundTruth& truth, int disparities, int width, Warnings& warnings);

// A --gt-scale other than 1 given for a PFM, whose values are disparities in pixels ("gt_scale_for_pfm").
void checkScaleForPfm(const std::string& gt_path, std::optional<double> given_scale, Warnings& warnings);

// More than 90 % bad pixels (error > 1 px) against the ground truth ("mostly_bad": check --gt-scale or the
// left/right order). what: whose map, e.g. "the model".
void checkAccuracy(const Metrics& m, const std::string& what, Warnings& warnings);

// The cheap left/right test: windows on a sparse grid of rows are matched at shifts -max_shift..max_shift; in a
// correctly ordered pair the winners lie at positive disparities (left x matches right x - d).
struct PairOrder {
  int positive = 0;  // textured windows whose best match is at a positive disparity
  int negative = 0;  // ... at a negative one (the pair reads as swapped)
  bool swapped() const { return negative >= 20 && negative > 2 * positive; }
};
PairOrder estimatePairOrder(const cv::Mat1b& left, const cv::Mat1b& right, int max_shift);
// Adds "left_right_swapped" when estimatePairOrder says so.
void checkPairOrder(const cv::Mat1b& left, const cv::Mat1b& right, int max_shift, Warnings& warnings);

}  // namespace stereo
