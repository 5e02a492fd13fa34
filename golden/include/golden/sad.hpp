// Golden model of block matching (the definition in stereo/sad_config.hpp), plain C++ on cv::Mat, one
// function per stage. Independent of rtl_model/: the testbench's scoreboard checks the SystemC model
// against this, so the two share no datapath code.
//
// Data flow (match()): with census, once per frame censusTransform(L), censusTransform(R) (golden/census.hpp).
// Per disparity d = 0 .. D-1:
//   absoluteDifference(L, R, d) or hammingDistance(censusL, censusR, d) -> windowSum(., w)
//     -> winnerTakeAll(., d, winner)   and, with the left-right check, rightWinnerTakeAll(., d, valid, right)
// then once per frame validRegion(size, config) masks the winner, leftRightCheck(map, right, N) and median3x3(map)
// (golden/consistency.hpp) follow when enabled. Only one disparity's cost image is alive at a time, so memory
// does not grow with D; match allocates its per-disparity images once per frame and rewrites them.
// With aggregation sgm the window costs of all D disparities are kept as a volume instead, aggregated along the
// paths (golden/sgm.hpp), and S(., d) is what winnerTakeAll and rightWinnerTakeAll fold for each d.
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

// Stage 3: valid region of the definition (255 inside): rows [m, H - m), columns [D - 1 + m, W - m), m = margin()
// (r, or r + c / 2 with census).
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

// What the whole model returns: the map the scoreboard compares, and the left-right check's count.
struct MatchResult {
  stereo::DisparityMap map;
  long long region_pixels = 0;  // pixels of the valid region (validRegion), all valid before the check
  long long lr_rejected = 0;    // of those, pixels the left-right check made invalid (0 without the check)

  // lr_rejected / region_pixels (0 for an empty region): report.json's accuracy.lr_rejected.
  double lrRejectedFraction() const {
    return region_pixels > 0 ? static_cast<double>(lr_rejected) / static_cast<double>(region_pixels) : 0.0;
  }
};

// The whole model: empty inputs or different sizes -> stereo::InputError; config or frame size outside the
// definition -> stereo::ConfigError (config.validateFrame). The map holds whole-pixel disparities (frac_bits 0):
// value = winning disparity (after the check and the median, when enabled) where valid and 0 elsewhere; valid =
// validRegion, less the pixels the left-right check rejected.
MatchResult match(const cv::Mat1b& left, const cv::Mat1b& right, const stereo::SadConfig& config);
// match(left, right, config).map.
stereo::DisparityMap computeSad(const cv::Mat1b& left, const cv::Mat1b& right, const stereo::SadConfig& config);

}  // namespace golden
