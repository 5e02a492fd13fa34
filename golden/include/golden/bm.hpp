// Golden model of the OpenCV StereoBM-compatible mode (stereo::BmConfig), plain C++ on cv::Mat, one function
// per stage, written from the measured behaviour of OpenCV 4.6 (docs/stereobm_behaviour.md), not from its code:
// it never calls cv::StereoBM. Tests compare it with cv::StereoBM pixel by pixel; the SystemC model is compared
// with it, stage by stage (BmStages).
//
// Data flow (minDisparity is 0, D = disparities, r = window / 2, cap = prefilter_cap):
//   prefilter(L), prefilter(R)            -> P_L, P_R in [0, 2 cap]
//   costVolume(P_L, P_R)                   -> SAD over the window for every disparity 0 .. D-1
//   textureSum(P_L)                        -> sum over the window of |P_L - cap|
//   winnerTakeAll                          -> lowest cost; ties go to the LARGEST disparity
//   texture check, uniqueness check        -> rejections (OpenCV's FILTERED)
//   subpixelDisparity                      -> CV_16S code (256 D + frac + 15) >> 4
//   leftRightRejects (disp12_max_diff >= 0), valid-region mask, speckleRejects (speckle filter)
//
// Regions. The searched region, rows [r, H - r) and columns [D - 1, W), is where cv::StereoBM computes a
// disparity; the valid region (golden::validRegion: columns [D - 1 + r, W - r)) is what it outputs, every other
// pixel being FILTERED. Inside the valid region the window never leaves the image. The columns between the two
// (the r columns at each side) are computed with clamped window columns (leftColumn / rightColumn) and are never
// output, but they take part in the left-right check, which OpenCV runs before masking the columns.
//
// OpenCV 4.6 bugs (docs/stereobm_behaviour.md), decisions:
// - Bug 1: with disp12_max_diff >= 0 on OpenCV's 32-bit path (prefilter_cap > 31 or window > 21) cv::StereoBM
//   reads a corrupted cost buffer (its int costs are written into a 16-bit matrix with the wrong stride), so its
//   left-right check rejects arbitrary pixels, differently from run to run with threads. NOT reproduced: the
//   model always uses the true winning cost, i.e. what OpenCV's 16-bit path computes. Compare with OpenCV only
//   where BmConfig::openCvShortPath() holds or the left-right check is off.
// - Bug 2: minDisparity > 0 leaves garbage at the start of row H - r. Not reachable: minDisparity is 0 here.
// - Not bugs, but where the model is defined and OpenCV is not: preFilterSize / 2 > height makes OpenCV's
//   normalized prefilter read rows outside the image (the model clamps rows); a uniqueness ratio large enough to
//   overflow minsad * ratio in 32 bits (> ~78000 on the 16-bit path) is evaluated here in 64 bits.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "golden/opencv_bm.hpp"
#include "stereo/bm_config.hpp"
#include "stereo/disparity_map.hpp"

namespace golden {

// Rows [r, H - r), columns [D - 1, W): the pixels for which a disparity is computed (see Regions above).
cv::Rect bmSearchRegion(cv::Size size, const stereo::BmConfig& config);

// ---- Stage 1: prefilter (both images, independently) ----

// x-Sobel, clipped: v = (P[y-1][x+1] - P[y-1][x-1]) + 2 (P[y][x+1] - P[y][x-1]) + (P[y+1][x+1] - P[y+1][x-1]),
// out = clamp(v, -cap, cap) + cap. Borders as OpenCV: columns 0 and W-1 are cap; rows outside the image are
// reflected without repeating the edge (row -1 = row 1, row H = row H-2); and because OpenCV produces rows in
// pairs, when H is odd the last row is all cap.
cv::Mat1b prefilterXSobel(const cv::Mat1b& image, int cap);

// Normalized response: s = size, g = s*s/8, scale_s = (1024 + g) / (2 g), scale_g = g * scale_s (integer
// division); box = sum over the s x s window, cross = 4 c + left + right + up + down, both with clamped
// (replicated) borders; out = clamp((cross * scale_g - box * scale_s) >> 10, -cap, cap) + cap (shift rounds
// toward minus infinity). For s >= 91 scale_s is 0 and every pixel is cap, as in OpenCV.
cv::Mat1b prefilterNormalized(const cv::Mat1b& image, int size, int cap);

// The prefilter config.prefilter names.
cv::Mat1b prefilter(const cv::Mat1b& image, const stereo::BmConfig& config);

// ---- Stage 2: matching cost ----

// Column of P_L and of P_R that window column u reads at disparity d, for a width-W image and D disparities.
// Both are u itself inside the valid region (right: u - d). In the margin columns of the searched region OpenCV
// clamps them separately: left to [0, W-1], right to [D-1, W-1] before subtracting d.
int leftColumn(int u, int width);
int rightColumn(int u, int d, int width, int disparities);

// cost(x, y, d) = sum over i, j in [-r, r] of |P_L(y+j, leftColumn(x+i)) - P_R(y+j, rightColumn(x+i, d))|,
// for every pixel of the searched region and every d in [0, D). Integer, at most BmConfig::maxCost().
class CostVolume {
 public:
  CostVolume() = default;
  // Costs of the pixels of region (inside an image of image_size), all zero until written.
  CostVolume(cv::Size image_size, cv::Rect region, int disparities);
  cv::Size imageSize() const { return image_size_; }
  const cv::Rect& region() const { return region_; }
  int disparities() const { return disparities_; }
  // The D costs of pixel (x, y), indexed by disparity; (x, y) must lie in region().
  const int* costs(int x, int y) const { return data_.data() + offset(x, y); }
  int* costs(int x, int y) { return data_.data() + offset(x, y); }

 private:
  std::size_t offset(int x, int y) const;
  cv::Size image_size_;
  cv::Rect region_;
  int disparities_ = 0;
  std::vector<int> data_;
};

CostVolume costVolume(const cv::Mat1b& prefiltered_left, const cv::Mat1b& prefiltered_right,
                      const stereo::BmConfig& config);

// Texture sum over the same window of |P_L(y+j, leftColumn(x+i)) - cap|, in the searched region (0 elsewhere).
cv::Mat1i textureSum(const cv::Mat1b& prefiltered_left, const stereo::BmConfig& config);

// ---- Stage 3: winner-take-all ----

// Per pixel of the searched region: the lowest cost and its disparity; among equal costs the largest disparity
// wins (OpenCV scans from the largest disparity and keeps the first strict minimum). 0 outside the region.
struct BmWinner {
  cv::Mat1s disparity;
  cv::Mat1i cost;
};
int bestDisparity(const int* costs, int disparities);
BmWinner winnerTakeAll(const CostVolume& volume);

// ---- Stage 4: rejections of the matching itself ----

// Texture: rejected when texture_sum < threshold (strict; threshold 0 rejects nothing). 255 = rejected.
cv::Mat1b textureRejects(const cv::Mat1i& texture_sum, cv::Rect searched, int threshold);

// Uniqueness (ratio > 0 only): with thresh = m + m * ratio / 100 (integer) for the winner's cost m, the pixel is
// rejected when any disparity other than winner-1, winner, winner+1 costs <= thresh.
bool isUnique(const int* costs, int disparities, int winner, int ratio);
cv::Mat1b uniquenessRejects(const CostVolume& volume, const BmWinner& winner, int ratio);

// ---- Stage 5: sub-pixel disparity and the CV_16S code ----

// Parabola-like offset in 1/256 pixel from the costs at winner-1 (prev), winner and winner+1 (next):
// den = prev + next - 2 best + |prev - next|, frac = den ? 256 (prev - next) / den : 0 (C division, truncating
// toward zero); |frac| <= 128.
int subpixelFraction(int prev, int best, int next);
// (256 d + frac + 15) >> 4: OpenCV rounds with +15, not +8.
std::int16_t encodeDisparity16(int disparity, int frac);
// Per pixel of the searched region: encodeDisparity16(winner, frac), frac = 0 when the winner is 0 or D-1.
cv::Mat1s subpixelDisparity(const CostVolume& volume, const BmWinner& winner);

// ---- Stage 6: software post-steps ----

// Left-right check as cv::StereoBM does it (cv::validateDisparity on the left costs; no right-view matching).
// Per row, over columns [D, W): each valid pixel x with code v votes for column x2 = x - ((v + 8) >> 4); the
// vote with the lowest cost (first x on ties) gives that column's "right" disparity. A valid pixel is rejected
// when both columns x - floor(v / 16) and x - ceil(v / 16) hold a right disparity differing from v by more than
// 16 * max_diff (a column without a vote does not reject). 255 = rejected.
cv::Mat1b leftRightRejects(const cv::Mat1s& code, const cv::Mat1b& valid, const cv::Mat1i& cost, int disparities,
                           int max_diff);

// Speckle filter (cv::filterSpeckles semantics): 4-connected components of valid pixels whose neighbours' codes
// differ by <= max_diff (1/16 pixel units: StereoBM does not scale speckleRange); every pixel of a component of
// at most max_size pixels is rejected. 255 = rejected.
cv::Mat1b speckleRejects(const cv::Mat1s& code, const cv::Mat1b& valid, int max_size, int max_diff);

// ---- The whole model ----

// Per-pixel flags of BmStages (bits; a rejection bit is set whenever that test fails, even if an earlier one
// already rejected the pixel, except that the left-right and speckle tests only see pixels still valid).
enum BmFlag : std::uint8_t {
  kBmSearched = 1,            // in the searched region: winner, cost, texture and code computed
  kBmInValidRegion = 2,       // in the valid region
  kBmLowTexture = 4,          // texture check failed
  kBmNotUnique = 8,           // uniqueness check failed
  kBmLeftRightMismatch = 16,  // left-right check failed
  kBmSpeckle = 32,            // removed by the speckle filter
};

struct BmStages {
  cv::Mat1b prefiltered_left, prefiltered_right;
  CostVolume cost_volume;  // the searched region's costs
  cv::Mat1i texture_sum;  // searched region, 0 elsewhere
  BmWinner winner;        // searched region, 0 elsewhere
  cv::Mat1s code;         // CV_16S code of the winner before any rejection; searched region, 0 elsewhere
  cv::Mat1b flags;        // BmFlag bits
  stereo::DisparityMap map;
};

// Empty inputs or different sizes -> stereo::InputError; config or frame outside what the mode accepts ->
// stereo::ConfigError (config.validateFrame). The map: frac_bits 4, value = the CV_16S code cv::StereoBM outputs
// (FILTERED = -16 included), valid = 255 where the code is not FILTERED.
//
// Which pixels vote in the left-right check: cv::StereoBM's, every matched pixel of the searched region
// (kSearchedRegion), or only those of the valid region (kValidRegion), the votes a pipeline that computes no
// clamped border window has: the SystemC model's scoreboard reference (docs/opencv_compat.md).
enum class BmVoters { kSearchedRegion, kValidRegion };
BmStages computeBmStages(const cv::Mat1b& left, const cv::Mat1b& right, const stereo::BmConfig& config,
                         BmVoters voters = BmVoters::kSearchedRegion);
stereo::DisparityMap computeBm(const cv::Mat1b& left, const cv::Mat1b& right, const stereo::BmConfig& config,
                               BmVoters voters = BmVoters::kSearchedRegion);

// The same parameters for golden::runStereoBM (cv::StereoBM), minDisparity 0.
BmParams toBmParams(const stereo::BmConfig& config);

}  // namespace golden
