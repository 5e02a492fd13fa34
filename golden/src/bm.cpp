// Golden model of the OpenCV StereoBM-compatible mode: each stage of golden/bm.hpp as its own function, written
// to be read against docs/stereobm_behaviour.md rather than to be fast. Integer arithmetic throughout, so the
// CV_16S output can equal cv::StereoBM's bit for bit. Knows OpenCV containers only; no SystemC, nothing from
// rtl_model/, and it never calls cv::StereoBM.
#include "golden/bm.hpp"

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <string>

#include "golden/sad.hpp"
#include "stereo/errors.hpp"

namespace golden {

namespace {

int clampTo(int v, int lo, int hi) { return std::min(std::max(v, lo), hi); }

// floor(v / 2^shift), also for negative v (where >> is implementation-defined before C++20).
int shiftRightFloor(int v, int shift) {
  return v >= 0 ? v >> shift : -static_cast<int>((-static_cast<long long>(v) + (1LL << shift) - 1) >> shift);
}

// cap + clamp(v, -cap, cap): the prefilters' output in [0, 2 cap].
uchar clip(int v, int cap) { return static_cast<uchar>(clampTo(v, -cap, cap) + cap); }

// Window sums of a per-column quantity over the searched region: value(y, u) is what window column u of row y
// contributes (u runs r columns beyond the region on each side, where leftColumn/rightColumn clamp). The sums are
// in image coordinates, 0 outside the region. golden::windowSum does the box sum.
template <class ColumnValue>
cv::Mat1i searchWindowSums(cv::Size size, cv::Rect region, int window, ColumnValue value) {
  const int r = window / 2;
  const int first_u = region.x - r;
  cv::Mat1w contribution(size.height, region.width + 2 * r);
  for (int y = 0; y < size.height; ++y)
    for (int k = 0; k < contribution.cols; ++k) contribution(y, k) = static_cast<ushort>(value(y, first_u + k));
  const cv::Mat1i sums = windowSum(contribution, window);
  cv::Mat1i out(size, 0);
  sums(cv::Rect(r, region.y, region.width, region.height)).copyTo(out(region));
  return out;
}

void requirePair(const cv::Mat1b& left, const cv::Mat1b& right) {
  if (left.empty() || right.empty()) throw stereo::InputError("computeBm: an input image is empty");
  if (left.size() != right.size())
    throw stereo::InputError("computeBm: left image is " + std::to_string(left.cols) + "x" +
                             std::to_string(left.rows) + " but right image is " + std::to_string(right.cols) +
                             "x" + std::to_string(right.rows));
}

}  // namespace

cv::Rect bmSearchRegion(cv::Size size, const stereo::BmConfig& config) {
  const int r = config.sad.radius();
  const int first_col = config.sad.disparities - 1;
  return cv::Rect(first_col, r, std::max(size.width - first_col, 0), std::max(size.height - 2 * r, 0));
}

// ---- Stage 1 ----

cv::Mat1b prefilterXSobel(const cv::Mat1b& image, int cap) {
  CV_Assert(!image.empty() && cap >= 1 && cap <= stereo::BmConfig::kMaxCap);
  const int rows = image.rows, cols = image.cols;
  cv::Mat1b out(image.size(), static_cast<uchar>(cap));
  // OpenCV filters rows two at a time and leaves an odd last row at cap.
  const int filtered_rows = rows - rows % 2;
  auto reflect = [rows](int y) { return y < 0 ? 1 : y >= rows ? rows - 2 : y; };
  for (int y = 0; y < filtered_rows; ++y) {
    const uchar* above = image[reflect(y - 1)];
    const uchar* here = image[y];
    const uchar* below = image[reflect(y + 1)];
    uchar* o = out[y];
    for (int x = 1; x < cols - 1; ++x) {
      const int v = (above[x + 1] - above[x - 1]) + 2 * (here[x + 1] - here[x - 1]) + (below[x + 1] - below[x - 1]);
      o[x] = clip(v, cap);
    }
  }
  return out;
}

cv::Mat1b prefilterNormalized(const cv::Mat1b& image, int size, int cap) {
  CV_Assert(!image.empty() && size % 2 == 1 && size >= 1 && cap >= 1 && cap <= stereo::BmConfig::kMaxCap);
  const int rows = image.rows, cols = image.cols, r = size / 2;
  const int g = size * size / 8;
  const int scale_s = (1024 + g) / (2 * g);
  const int scale_g = g * scale_s;
  auto at = [&](int y, int x) { return int{image(clampTo(y, 0, rows - 1), clampTo(x, 0, cols - 1))}; };

  // Box sum with replicated borders, separably: columns over rows [y - r, y + r], then along the row.
  cv::Mat1i column_sum(image.size(), 0);
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x)
      for (int j = -r; j <= r; ++j) column_sum(y, x) += at(y + j, x);

  cv::Mat1b out(image.size());
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) {
      int box = 0;
      for (int i = -r; i <= r; ++i) box += column_sum(y, clampTo(x + i, 0, cols - 1));
      const int cross = 4 * at(y, x) + at(y, x - 1) + at(y, x + 1) + at(y - 1, x) + at(y + 1, x);
      out(y, x) = clip(shiftRightFloor(cross * scale_g - box * scale_s, 10), cap);
    }
  return out;
}

cv::Mat1b prefilter(const cv::Mat1b& image, const stereo::BmConfig& config) {
  return config.prefilter == stereo::BmPrefilter::kXSobel
             ? prefilterXSobel(image, config.prefilter_cap)
             : prefilterNormalized(image, config.prefilter_size, config.prefilter_cap);
}

// ---- Stage 2 ----

int leftColumn(int u, int width) { return clampTo(u, 0, width - 1); }

int rightColumn(int u, int d, int width, int disparities) { return clampTo(u, disparities - 1, width - 1) - d; }

CostVolume::CostVolume(cv::Size image_size, cv::Rect region, int disparities)
    : image_size_(image_size),
      region_(region),
      disparities_(disparities),
      data_(static_cast<std::size_t>(region.area()) * static_cast<std::size_t>(disparities), 0) {
  CV_Assert(disparities > 0 && region.x >= 0 && region.y >= 0 && region.br().x <= image_size.width &&
            region.br().y <= image_size.height);
}

std::size_t CostVolume::offset(int x, int y) const {
  CV_DbgAssert(region_.contains(cv::Point(x, y)));
  return (static_cast<std::size_t>(y - region_.y) * static_cast<std::size_t>(region_.width) +
          static_cast<std::size_t>(x - region_.x)) *
         static_cast<std::size_t>(disparities_);
}

CostVolume costVolume(const cv::Mat1b& prefiltered_left, const cv::Mat1b& prefiltered_right,
                      const stereo::BmConfig& config) {
  CV_Assert(prefiltered_left.size() == prefiltered_right.size());
  const cv::Size size = prefiltered_left.size();
  const int disparities = config.sad.disparities;
  const cv::Rect region = bmSearchRegion(size, config);
  CostVolume volume(size, region, disparities);
  // One disparity at a time: the absolute differences of every window column, then their window sums.
  for (int d = 0; d < disparities; ++d) {
    const cv::Mat1i sums = searchWindowSums(size, region, config.sad.window, [&](int y, int u) {
      return std::abs(int{prefiltered_left(y, leftColumn(u, size.width))} -
                      int{prefiltered_right(y, rightColumn(u, d, size.width, disparities))});
    });
    for (int y = region.y; y < region.br().y; ++y)
      for (int x = region.x; x < region.br().x; ++x) volume.costs(x, y)[d] = sums(y, x);
  }
  return volume;
}

cv::Mat1i textureSum(const cv::Mat1b& prefiltered_left, const stereo::BmConfig& config) {
  const cv::Size size = prefiltered_left.size();
  const int cap = config.prefilter_cap;
  return searchWindowSums(size, bmSearchRegion(size, config), config.sad.window, [&](int y, int u) {
    return std::abs(int{prefiltered_left(y, leftColumn(u, size.width))} - cap);
  });
}

// ---- Stage 3 ----

int bestDisparity(const int* costs, int disparities) {
  // From the largest disparity down, keeping the first strict minimum: ties go to the larger disparity.
  int best = disparities - 1;
  for (int d = disparities - 2; d >= 0; --d)
    if (costs[d] < costs[best]) best = d;
  return best;
}

BmWinner winnerTakeAll(const CostVolume& volume) {
  const cv::Rect& region = volume.region();
  BmWinner winner{cv::Mat1s(volume.imageSize(), 0), cv::Mat1i(volume.imageSize(), 0)};
  for (int y = region.y; y < region.br().y; ++y)
    for (int x = region.x; x < region.br().x; ++x) {
      const int* costs = volume.costs(x, y);
      const int d = bestDisparity(costs, volume.disparities());
      winner.disparity(y, x) = static_cast<short>(d);
      winner.cost(y, x) = costs[d];
    }
  return winner;
}

// ---- Stage 4 ----

cv::Mat1b textureRejects(const cv::Mat1i& texture_sum, cv::Rect searched, int threshold) {
  cv::Mat1b out(texture_sum.size(), 0);
  for (int y = searched.y; y < searched.br().y; ++y)
    for (int x = searched.x; x < searched.br().x; ++x)
      if (texture_sum(y, x) < threshold) out(y, x) = 255;
  return out;
}

bool isUnique(const int* costs, int disparities, int winner, int ratio) {
  if (ratio <= 0) return true;  // OpenCV skips the check at ratio 0
  const long long best = costs[winner];
  const long long thresh = best + best * ratio / 100;
  for (int d = 0; d < disparities; ++d)
    if (std::abs(d - winner) > 1 && costs[d] <= thresh) return false;
  return true;
}

cv::Mat1b uniquenessRejects(const CostVolume& volume, const BmWinner& winner, int ratio) {
  const cv::Rect& region = volume.region();
  cv::Mat1b out(volume.imageSize(), 0);
  for (int y = region.y; y < region.br().y; ++y)
    for (int x = region.x; x < region.br().x; ++x)
      if (!isUnique(volume.costs(x, y), volume.disparities(), winner.disparity(y, x), ratio)) out(y, x) = 255;
  return out;
}

// ---- Stage 5 ----

int subpixelFraction(int prev, int best, int next) {
  const int den = prev + next - 2 * best + std::abs(prev - next);
  return den != 0 ? 256 * (prev - next) / den : 0;  // C++ division truncates toward zero, as OpenCV's
}

std::int16_t encodeDisparity16(int disparity, int frac) {
  return static_cast<std::int16_t>(shiftRightFloor(256 * disparity + frac + 15, 4));
}

cv::Mat1s subpixelDisparity(const CostVolume& volume, const BmWinner& winner) {
  const cv::Rect& region = volume.region();
  const int last = volume.disparities() - 1;
  cv::Mat1s out(volume.imageSize(), 0);
  for (int y = region.y; y < region.br().y; ++y)
    for (int x = region.x; x < region.br().x; ++x) {
      const int* costs = volume.costs(x, y);
      const int d = winner.disparity(y, x);
      const int frac = d > 0 && d < last ? subpixelFraction(costs[d - 1], costs[d], costs[d + 1]) : 0;
      out(y, x) = encodeDisparity16(d, frac);
    }
  return out;
}

// ---- Stage 6 ----

cv::Mat1b leftRightRejects(const cv::Mat1s& code, const cv::Mat1b& valid, const cv::Mat1i& cost, int disparities,
                           int max_diff) {
  CV_Assert(code.size() == valid.size() && code.size() == cost.size() && disparities > 0 && max_diff >= 0);
  const int cols = code.cols;
  const int tolerance = 16 * max_diff;
  cv::Mat1b out(code.size(), 0);
  std::vector<int> right_code(static_cast<std::size_t>(cols)), right_cost(static_cast<std::size_t>(cols));
  for (int y = 0; y < code.rows; ++y) {
    std::fill(right_cost.begin(), right_cost.end(), INT_MAX);
    std::fill(right_code.begin(), right_code.end(), stereo::BmConfig::kFiltered);
    // The right view's disparities, as the lowest-cost left pixel landing on each right column.
    for (int x = disparities; x < cols; ++x) {
      if (!valid(y, x)) continue;
      const int v = code(y, x);
      const int x2 = x - ((v + 8) >> 4);
      CV_Assert(x2 >= 0 && x2 < cols);
      if (cost(y, x) < right_cost[x2]) {
        right_cost[x2] = cost(y, x);
        right_code[x2] = v;
      }
    }
    // A pixel survives when the right disparity at either neighbouring whole-pixel match agrees with it.
    auto disagrees = [&](int xr, int v) {
      return xr >= 0 && xr < cols && right_code[xr] != stereo::BmConfig::kFiltered &&
             std::abs(right_code[xr] - v) > tolerance;
    };
    for (int x = disparities; x < cols; ++x) {
      if (!valid(y, x)) continue;
      const int v = code(y, x);
      if (disagrees(x - (v >> 4), v) && disagrees(x - ((v + 15) >> 4), v)) out(y, x) = 255;
    }
  }
  return out;
}

cv::Mat1b speckleRejects(const cv::Mat1s& code, const cv::Mat1b& valid, int max_size, int max_diff) {
  CV_Assert(code.size() == valid.size());
  cv::Mat1b out(code.size(), 0);
  cv::Mat1b seen(code.size(), 0);
  std::vector<cv::Point> component;
  const cv::Point steps[] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  const cv::Rect image(cv::Point(0, 0), code.size());
  for (int y = 0; y < code.rows; ++y)
    for (int x = 0; x < code.cols; ++x) {
      if (!valid(y, x) || seen(y, x)) continue;
      // Grow the component breadth-first; `component` doubles as the queue.
      component.assign(1, cv::Point(x, y));
      seen(y, x) = 255;
      for (std::size_t i = 0; i < component.size(); ++i) {
        const cv::Point p = component[i];
        for (const cv::Point& step : steps) {
          const cv::Point q = p + step;
          if (image.contains(q) && valid(q) && !seen(q) && std::abs(code(q) - code(p)) <= max_diff) {
            seen(q) = 255;
            component.push_back(q);
          }
        }
      }
      if (component.size() <= static_cast<std::size_t>(std::max(max_size, 0)))
        for (const cv::Point& p : component) out(p) = 255;
    }
  return out;
}

// ---- The whole model ----

BmStages computeBmStages(const cv::Mat1b& left, const cv::Mat1b& right, const stereo::BmConfig& config,
                         BmVoters voters) {
  requirePair(left, right);
  config.validateFrame(left.cols, left.rows);
  const cv::Size size = left.size();

  BmStages s;
  s.prefiltered_left = prefilter(left, config);
  s.prefiltered_right = prefilter(right, config);
  s.cost_volume = costVolume(s.prefiltered_left, s.prefiltered_right, config);
  s.texture_sum = textureSum(s.prefiltered_left, config);
  s.winner = winnerTakeAll(s.cost_volume);
  s.code = subpixelDisparity(s.cost_volume, s.winner);

  const cv::Rect searched = s.cost_volume.region();
  const cv::Mat1b low_texture = textureRejects(s.texture_sum, searched, config.texture_threshold);
  const cv::Mat1b not_unique = uniquenessRejects(s.cost_volume, s.winner, config.uniqueness_ratio);
  const cv::Mat1b in_region = validRegion(size, config.sad);

  s.flags = cv::Mat1b(size, 0);
  s.flags(searched).setTo(kBmSearched);
  s.flags += in_region & kBmInValidRegion;
  s.flags += low_texture & kBmLowTexture;
  s.flags += not_unique & kBmNotUnique;

  // Pixels that matched: searched, textured and unique. cv::StereoBM's left-right check sees all of them,
  // including the margin columns outside the valid region; kValidRegion keeps only the valid region's votes (the
  // check's result outside it is masked below either way).
  cv::Mat1b matched(size, 0);
  matched(searched).setTo(255);
  matched &= ~(low_texture | not_unique);
  if (config.leftRightCheck()) {
    const cv::Mat1b mismatch =
        leftRightRejects(s.code, voters == BmVoters::kValidRegion ? cv::Mat1b(matched & in_region) : matched,
                         s.winner.cost, config.sad.disparities, config.disp12_max_diff);
    s.flags += mismatch & kBmLeftRightMismatch;
    matched &= ~mismatch;
  }
  cv::Mat1b valid = matched & in_region;
  if (config.speckleFilter()) {
    const cv::Mat1b speckle = speckleRejects(s.code, valid, config.speckle_window_size, config.speckle_range);
    s.flags += speckle & kBmSpeckle;
    valid &= ~speckle;
  }

  s.map.frac_bits = stereo::BmConfig::kFracBits;
  s.map.value = cv::Mat1s(size, stereo::BmConfig::kFiltered);
  s.code.copyTo(s.map.value, valid);
  s.map.valid = valid;
  return s;
}

stereo::DisparityMap computeBm(const cv::Mat1b& left, const cv::Mat1b& right, const stereo::BmConfig& config,
                               BmVoters voters) {
  return computeBmStages(left, right, config, voters).map;
}

BmParams toBmParams(const stereo::BmConfig& config) {
  BmParams p;
  p.num_disparities = config.sad.disparities;
  p.block_size = config.sad.window;
  p.min_disparity = 0;
  p.prefilter_type = static_cast<int>(config.prefilter);
  p.prefilter_size = config.prefilter_size;
  p.prefilter_cap = config.prefilter_cap;
  p.texture_threshold = config.texture_threshold;
  p.uniqueness_ratio = config.uniqueness_ratio;
  p.speckle_window_size = config.speckle_window_size;
  p.speckle_range = config.speckle_range;
  p.disp12_max_diff = config.disp12_max_diff;
  return p;
}

}  // namespace golden
