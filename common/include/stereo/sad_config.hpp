// The SAD matching definition (SadConfig), the design's limits and the error type of every parameter check.
// Part of the one source of truth for parameters (stereo/config.hpp gathers them). Plain C++17, no dependencies.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace stereo {

// Raised for a parameter or input outside what the design supports; what() is one line.
class ConfigError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Bits of an unsigned register holding 0 .. max_value (at least 1).
inline int bitsFor(std::uint32_t max_value) {
  int bits = 1;
  while (bits < 32 && (max_value >> bits) != 0u) ++bits;
  return bits;
}

// Limits of the design, shared by checks and documentation.
struct Limits {
  static constexpr int kMinWindow = 3;
  static constexpr int kMaxWindow = 31;
  static constexpr int kMinDisparities = 1;
  static constexpr int kMaxDisparities = 256;
  static constexpr int kMaxLineWidth = 8192;  // the column counter is 13 bits wide
  static constexpr int kMaxHeight = 8192;     // the row counter is 13 bits wide
};

// How the matching costs are combined before the winner-take-all: a window sum (box, the reference design), or
// semi-global matching along up to four causal raster paths (sgm, defined at SadConfig).
enum class Aggregation { kBox, kSgm };

// The SGM paths, as bits of SadConfig::sgm_paths: each names the neighbour q = p - r the path comes from.
namespace sgm_path {
inline constexpr unsigned kLeft = 1u;      // L: q = (x - 1, y)
inline constexpr unsigned kTopLeft = 2u;   // TL: q = (x - 1, y - 1)
inline constexpr unsigned kTop = 4u;       // T: q = (x, y - 1)
inline constexpr unsigned kTopRight = 8u;  // TR: q = (x + 1, y - 1)
inline constexpr unsigned kAll = 15u;
inline constexpr int kCount = 4;
// The paths in this order (bit i = kOrder[i]), with their names as the command line spells them.
inline constexpr unsigned kOrder[kCount] = {kLeft, kTopLeft, kTop, kTopRight};
inline constexpr const char* kNames[kCount] = {"L", "TL", "T", "TR"};
// The column step dx of q = (x + dx, y + dy) and the row step dy, per bit index.
inline constexpr int kDx[kCount] = {-1, -1, 0, 1};
inline constexpr int kDy[kCount] = {0, -1, -1, -1};
}  // namespace sgm_path

// "L,TL,T,TR" (the paths of mask in kOrder, comma-separated) and back; parseSgmPaths accepts the names in any order
// and case, or "all", and throws ConfigError (one line) for an unknown, repeated or empty list.
std::string sgmPathsName(unsigned mask);
unsigned parseSgmPaths(const std::string& text);

// The matching cost of one pixel pair: the absolute difference of raw grey levels (the reference design), or the
// Hamming distance of the two pixels' census vectors.
enum class CostFunction { kSad, kCensus };

// Block matching as both models define it (the golden model, golden/sad.hpp, is the authority):
// - cost(x, y, d) = sum over the w x w window of the per-pixel cost of L(x + i, y + j) and R(x + i - d, y + j),
//   d in [0, disparities), winner-take-all, ties to the larger disparity (cv::StereoBM's rule).
//   SAD: per-pixel cost |L - R|. Census (c = census_window): per pixel a c^2 - 1 bit vector, bit k = 1 when the k-th
//   neighbour of the c x c window (raster order, top-left first, centre skipped) is strictly darker than the centre;
//   per-pixel cost = Hamming distance of the two vectors.
// - Valid output region: rows [m, H - m) and columns [disparities - 1 + m, W - m), m = margin() = r (+ c / 2 with
//   census), r = window / 2 (cv::StereoBM's region with minDisparity 0, shrunk so no census window leaves the image).
// - lr_check N >= 0 (off: kOff): right disparity at right column xr = winner over d of the same window cost at left
//   column xr + d, only left columns inside the valid region, ties to the larger d; a valid left pixel with
//   disparity dL stays valid when the right disparity at x - dL exists and |dR - dL| <= N, else it is rejected.
// - median 3 (off: kOff): after the check, each valid pixel whose 3 x 3 neighbourhood is all valid takes the median of
//   the nine disparities; every other pixel passes unchanged.
// - aggregation sgm (semi-global matching; box = the window sum above, the default): the cost volume C(p, d) is the
//   window cost above (window 1 allowed: the pixel's own cost) over the valid region V. For each path r in sgm_paths
//   and q = p - r (sgm_path::kDx, kDy):
//     L_r(p, d) = C(p, d)                                                             when q is outside V, else
//     L_r(p, d) = C(p, d) + min(L_r(q, d), L_r(q, d - 1) + P1, L_r(q, d + 1) + P1, M_r(q) + P2) - M_r(q),
//   M_r(q) = min over k of L_r(q, k), the d - 1 / d + 1 terms left out at the ends of [0, D). S(p, d) = the sum of
//   L_r(p, d) over the paths replaces the window cost everywhere after it: the winner, the left-right check's right
//   disparities and so the median. 0 <= L_r <= maxCost() + P2 exactly (the min is at most M_r(q) + P2 and at least
//   M_r(q)), so every width is derived from that bound and nothing saturates (PipelineConfig::sgmPathBits()).
// - hole_fill (off by default): last, after the check and the median, with m = margin() and x0 = firstValidColumn():
//   in rows [m, H - m), from x0 + 1 to W - 1 in turn, an invalid pixel takes the disparity of its left neighbour
//   (x - 1, y) when that one is valid (as it is now: a run of invalid pixels takes the nearest valid pixel to its
//   left in the row, within columns >= x0; the right margin [W - m, W) included); then in rows [H - m, H), from
//   top to bottom, every pixel of columns >= x0 takes the value and validity of the pixel above it. The top m rows
//   and the left x0 columns stay invalid. In a left-referenced map the pixels the check rejects at an occlusion lie
//   just right of the background they belong to, so the left neighbour is the background's disparity.
// cost, census_window, lr_check, median, aggregation and hole_fill belong to the plain matcher (Mode::kSad) only; BmConfig
// rejects them.
struct SadConfig {
  static constexpr int kOff = -1;            // lr_check and median: the stage is not run
  static constexpr int kMinCensusWindow = 3;
  static constexpr int kMaxCensusWindow = 9;  // 80-bit census vectors
  static constexpr int kMaxCensusBits = kMaxCensusWindow * kMaxCensusWindow - 1;
  static constexpr int kMedianSize = 3;        // the only median size the design has
  static constexpr int kMinSgmWindow = 1;      // with aggregation sgm the window may be a single pixel
  static constexpr int kMaxSgmP2 = 65535;      // P1 < P2 <= this (16-bit penalty registers)
  // SGM defaults, chosen on the Middlebury tuning scenes for census c5, window 3 with --lr-check 2 (the best mean
  // bad1 at the reference's coverage; docs/accuracy.md, "Semi-global matching", states how): the left and top
  // paths only (one row of path costs to store), P1 = 72 and P2 = 288 (8 and 32 per window pixel). The penalties
  // are window costs: another window or cost function wants them scaled (about window^2 for census).
  static constexpr unsigned kDefaultSgmPaths = sgm_path::kLeft | sgm_path::kTop;
  static constexpr int kDefaultSgmP1 = 72;
  static constexpr int kDefaultSgmP2 = 288;

  int window = 9;
  int disparities = 64;
  CostFunction cost = CostFunction::kSad;
  int census_window = 5;  // c, read only with CostFunction::kCensus
  int lr_check = kOff;    // N: largest |dR - dL| kept
  int median = kOff;      // kOff or kMedianSize
  Aggregation aggregation = Aggregation::kBox;
  unsigned sgm_paths = kDefaultSgmPaths;  // sgm_path bits, read only with Aggregation::kSgm
  int sgm_p1 = kDefaultSgmP1;             // P1, read only with Aggregation::kSgm
  int sgm_p2 = kDefaultSgmP2;             // P2
  bool hole_fill = false;                 // fill invalid pixels from the left, the bottom rows from above

  bool census() const { return cost == CostFunction::kCensus; }
  bool lrCheck() const { return lr_check >= 0; }
  bool medianFilter() const { return median == kMedianSize; }
  bool sgm() const { return aggregation == Aggregation::kSgm; }
  bool holeFill() const { return hole_fill; }
  // A stage after the winner-take-all that reads later pixels or rewrites validity: the check, the median or the
  // hole fill (the hardware's delayed output, whose last pixels are flushed through those stages).
  bool delayedOutput() const { return lrCheck() || medianFilter() || holeFill(); }
  bool sgmPath(unsigned path) const { return sgm() && (sgm_paths & path) != 0u; }
  // Paths aggregated: 0 with box, 1 .. 4 with sgm.
  int sgmPathCount() const { return sgm() ? __builtin_popcount(sgm_paths & sgm_path::kAll) : 0; }
  // Anything beyond the reference design's plain SAD (what the OpenCV mode cannot take).
  bool extended() const { return census() || lrCheck() || medianFilter() || sgm() || holeFill(); }

  int radius() const { return window / 2; }
  // c / 2 with census, else 0: how far a census window reaches beyond its centre.
  int censusRadius() const { return census() ? census_window / 2 : 0; }
  // How far the valid region stays from the top, bottom and right edges: r + censusRadius().
  int margin() const { return radius() + censusRadius(); }
  int firstValidRow() const { return margin(); }
  int firstValidColumn() const { return disparities - 1 + margin(); }
  // Smallest frame the definition accepts: at least one valid column (and row) plus one column of margin,
  // i.e. width >= disparities + window (+ 2 c / 2 with census), height >= window (+ 2 c / 2).
  int minWidth() const { return disparities + window + 2 * censusRadius(); }
  int minHeight() const { return window + 2 * censusRadius(); }

  // Bits of one census vector: c^2 - 1 (0 with SAD).
  int censusBits() const { return census() ? census_window * census_window - 1 : 0; }
  // Largest per-pixel cost: 255 (|L - R|) or c^2 - 1 (Hamming distance).
  std::uint32_t maxPixelCost() const { return census() ? static_cast<std::uint32_t>(censusBits()) : 255u; }
  // Largest window cost: window^2 * maxPixelCost() (window^2 * 255 with SAD, window^2 * (c^2 - 1) with census).
  std::uint32_t maxCost() const { return static_cast<std::uint32_t>(window) * window * maxPixelCost(); }
  // SGM: the largest L_r (maxCost() + P2) and the largest S (paths x that); 0 with box.
  std::uint32_t maxPathCost() const { return sgm() ? maxCost() + static_cast<std::uint32_t>(sgm_p2) : 0u; }
  std::uint32_t maxAggregatedCost() const {
    return sgm() ? static_cast<std::uint32_t>(sgmPathCount()) * maxPathCost() : maxCost();
  }

  // Throws ConfigError with a one-line reason naming the parameter.
  void validate() const;
  // Throws ConfigError when a width x height frame cannot be processed with this definition.
  void validateFrame(int width, int height) const;
  // "sad" or "census" (the command line's and report.json's spelling).
  const char* costName() const { return census() ? "census" : "sad"; }
  // "box" or "sgm" (the command line's spelling).
  const char* aggregationName() const { return sgm() ? "sgm" : "box"; }
};

}  // namespace stereo
