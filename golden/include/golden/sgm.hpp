// Golden model of semi-global matching (aggregation sgm, defined at stereo::SadConfig in stereo/sad_config.hpp),
// plain C++ on std containers, one function per stage. Shares no code with rtl_model/.
//
// Data flow (golden::match with config.sgm()):
//   sgm::costVolume(L, R, config)         C(p, d): the window cost of the box matcher at every p of V
//   sgm::pathCost(C, config, path)        L_r(p, d) for one path bit, in raster order over V
//   sgm::aggregate(C, config)             S(p, d) = sum of L_r over config.sgm_paths
// then S, one disparity at a time (sgm::slices), takes the window cost's place in winnerTakeAll and
// rightWinnerTakeAll (golden/sad.hpp, golden/consistency.hpp), so the ties, the left-right check and the median are
// the box matcher's.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "stereo/config.hpp"

namespace golden::sgm {

// A frame of D costs per pixel, the D costs of a pixel contiguous: index ((y * cols) + x) * disparities + d.
// Pixels outside the valid region V hold 0 in every volume below.
struct CostVolume {
  int rows = 0;
  int cols = 0;
  int disparities = 0;
  std::vector<std::int32_t> data;

  CostVolume() = default;
  CostVolume(int rows_, int cols_, int disparities_);
  std::int32_t* at(int y, int x) { return data.data() + (static_cast<std::size_t>(y) * cols + x) * disparities; }
  const std::int32_t* at(int y, int x) const {
    return data.data() + (static_cast<std::size_t>(y) * cols + x) * disparities;
  }
  std::int32_t& operator()(int y, int x, int d) { return at(y, x)[d]; }
  std::int32_t operator()(int y, int x, int d) const { return at(y, x)[d]; }
};

// Stage 1: C(p, d) over V, the window cost of the box matcher (SAD or census, window 1 allowed); 0 outside V.
// Inputs as golden::match takes them (same size, a frame config.validateFrame accepts).
CostVolume costVolume(const cv::Mat1b& left, const cv::Mat1b& right, const stereo::SadConfig& config);

// Stage 2: L_r(p, d) for the single path bit `path` (stereo::sgm_path::kLeft, kTopLeft, kTop or kTopRight) over V,
// with config.sgm_p1 and sgm_p2: L_r = C where q = p + (kDx, kDy) lies outside V, else the recursion of the
// definition, the d - 1 / d + 1 terms left out at d = 0 and d = D - 1. 0 outside V.
CostVolume pathCost(const CostVolume& cost, const stereo::SadConfig& config, unsigned path);

// Stage 3: S(p, d), the sum of pathCost over the paths of config.sgm_paths.
CostVolume aggregate(const CostVolume& cost, const stereo::SadConfig& config);

// The frames of a volume, one per disparity d (out[d](y, x) = volume(y, x, d)), as the winner-take-all stages take
// a window cost.
std::vector<cv::Mat1i> slices(const CostVolume& volume);

}  // namespace golden::sgm
