// Golden model of the stages after winner-take-all (definitions in stereo/sad_config.hpp): the
// left-right consistency check and the 3 x 3 median, plain C++, one function per stage. Shares no code with
// rtl_model/.
//
// Left-right check, folded one disparity at a time beside the left winner (golden/sad.hpp):
//   rightWinnerTakeAll(cost_d, d, valid, right)  for d = 0 .. D-1, then  leftRightCheck(map, right, N).
// The right image's disparity at right column xr is the winner over d of the same window cost the left winner
// sees, cost(xr + d, y, d), taking only left columns xr + d inside the valid region, ties to the larger d.
// A valid left pixel (x, y) with disparity dL stays valid when the right disparity at (x - dL, y) exists and
// |dR - dL| <= N; otherwise it becomes invalid (value 0) and counts as rejected.
#pragma once

#include <opencv2/core.hpp>

#include "stereo/config.hpp"
#include "stereo/disparity_map.hpp"

namespace golden {

struct RightWinner {
  cv::Mat1i cost;       // lowest cost so far per right pixel; INT_MAX before the first candidate
  cv::Mat1s disparity;  // the disparity that produced it; 0 before the first candidate
  cv::Mat1b exists;     // 255 once a candidate has been folded: the right disparity exists

  explicit RightWinner(cv::Size size);
};

// Folds disparity d: for every right pixel (xr, y) whose left pixel (xr + d, y) is inside `valid` (255), the cost
// at that left pixel competes; a cost equal to the best replaces it (fold d in ascending order: ties go to the
// larger disparity).
void rightWinnerTakeAll(const cv::Mat1i& cost, int d, const cv::Mat1b& valid, RightWinner& winner);

// Invalidates (valid 0, value 0) every valid pixel of map (frac_bits 0) whose right disparity is missing or differs
// by more than max_difference (>= 0). Returns the number of pixels it invalidated.
long long leftRightCheck(stereo::DisparityMap& map, const RightWinner& right, int max_difference);

// The 3 x 3 median: each valid pixel whose 3 x 3 neighbourhood lies inside the image and is all valid takes the
// median (5th smallest) of those nine values, read from the input map; every other pixel, and every validity
// flag, passes unchanged.
stereo::DisparityMap median3x3(const stereo::DisparityMap& map);

// The hole fill (config.hole_fill, defined at stereo::SadConfig): in rows [m, H - m) each invalid pixel of columns
// (x0, W) takes its left neighbour's value when that one is valid, left to right (so a run takes the nearest valid
// pixel to its left); then each pixel of columns [x0, W) in rows [H - m, H) takes the value and validity of the
// pixel above, top to bottom. m = config.margin(), x0 = config.firstValidColumn(). Returns the pixels it made valid.
long long holeFill(stereo::DisparityMap& map, const stereo::SadConfig& config);

}  // namespace golden
