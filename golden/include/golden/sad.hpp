// Golden model of SAD block matching (the definition in stereo/config.hpp), plain C++ on cv::Mat, one
// function per stage. Independent of rtl_model/: the testbench's scoreboard checks the SystemC model
// against this, so the two share no datapath code.
//
// Data flow per disparity d = 0 .. D-1:
//   absoluteDifference(L, R, d) -> windowSum(., w) -> winnerTakeAll(., d, winner)
// and once per frame validRegion(size, config) masks the winner. Only one disparity's cost image is alive
// at a time, so memory does not grow with D; computeSad allocates its three per-disparity images once per frame.
#pragma once

#include <opencv2/core.hpp>

#include "stereo/config.hpp"
#include "stereo/disparity_map.hpp"

namespace golden {

// Stage 1: |L(x, y) - R(x - d, y)| for one disparity; columns x < d (no right pixel) are set to 0
// (they never reach a valid output).
cv::Mat1w absoluteDifference(const cv::Mat1b& left, const cv::Mat1b& right, int d);
// The same into `out`, which is (re)allocated only when its size or type differs.
void absoluteDifference(const cv::Mat1b& left, const cv::Mat1b& right, int d, cv::Mat1w& out);

// Stage 2: sum over the window x window neighbourhood centred on each pixel; pixels whose window leaves the
// image are set to 0 (outside the valid region). window must be odd and positive.
cv::Mat1i windowSum(const cv::Mat1w& cost, int window);
// The same into `out`, with `column_sum` as the vertical pass's scratch image; both are (re)allocated only when
// their size or type differs, so a caller looping over disparities allocates them once.
void windowSum(const cv::Mat1w& cost, int window, cv::Mat1i& out, cv::Mat1i& column_sum);

// Stage 3: valid region of the definition (255 inside): rows [r, H - r), columns [D - 1 + r, W - r).
cv::Mat1b validRegion(cv::Size size, const stereo::SadConfig& config);

// Stage 4: winner-take-all, folded one disparity at a time. Per pixel the winner holds the lowest cost seen so
// far and its disparity. Disparities must be folded in ascending order; a cost equal to the best replaces it,
// so ties go to the larger disparity (cv::StereoBM's rule).
struct Winner {
  cv::Mat1i cost;       // lowest cost so far; INT_MAX before the first fold
  cv::Mat1s disparity;  // the disparity that produced it; 0 before the first fold

  explicit Winner(cv::Size size);
};
void winnerTakeAll(const cv::Mat1i& cost, int d, Winner& winner);

// The whole model: empty inputs or different sizes -> stereo::InputError; config or frame size outside the
// definition -> stereo::ConfigError (config.validateFrame). Returns whole-pixel disparities (frac_bits 0):
// value = winning disparity where valid and 0 elsewhere, valid = validRegion.
stereo::DisparityMap computeSad(const cv::Mat1b& left, const cv::Mat1b& right, const stereo::SadConfig& config);

}  // namespace golden
