// The sweep: elaboration of every grid point, its formulas and estimate, the Pareto front, the cheapest fit.
#include "sweep.hpp"

#include <algorithm>
#include <tuple>

#include "report.hpp"
#include "timing.hpp"

namespace dse {

namespace {
// "_sgm-L-TL-T_16_128" with SGM aggregation, else "".
std::string sgmLabel(const stereo::SadConfig& s) {
  if (!s.sgm()) return "";
  std::string paths = stereo::sgmPathsName(s.sgm_paths);
  std::replace(paths.begin(), paths.end(), ',', '-');
  return "_sgm-" + paths + "_" + std::to_string(s.sgm_p1) + "_" + std::to_string(s.sgm_p2);
}
}  // namespace

std::string Point::label() const {
  std::string l = "w" + std::to_string(config.sad.window) + "_d" + std::to_string(config.sad.disparities) + "_p" +
                  std::to_string(config.parallel_units);
  const stereo::SadConfig& s = config.sad;
  if (!config.openCvMode())
    return l + (s.census() ? "_census" + std::to_string(s.census_window) : "") + sgmLabel(s) +
           (s.lrCheck() ? "_lr" + std::to_string(s.lr_check) : "") + (s.medianFilter() ? "_med3" : "") + (s.holeFill() ? "_fill" : "");
  return "bm_" + l + (variants > 1 ? "_v" + std::to_string(variant) : "");
}

std::string Point::matching() const {
  if (config.openCvMode()) return config.bm.describe();
  const stereo::SadConfig& s = config.sad;
  std::string m = s.census() ? "cost=census c=" + std::to_string(s.census_window) : "";
  if (s.lrCheck()) m += (m.empty() ? "" : " ") + std::string("lr=") + std::to_string(s.lr_check);
  if (s.medianFilter()) m += (m.empty() ? "" : " ") + std::string("median=3");
  if (s.holeFill()) m += (m.empty() ? "" : " ") + std::string("fill");
  if (s.sgm()) {
    std::string paths = stereo::sgmPathsName(s.sgm_paths);
    std::replace(paths.begin(), paths.end(), ',', '+');  // sweep.csv's fields are comma-separated
    m += (m.empty() ? "" : " ") + std::string("sgm=") + paths + " p1=" + std::to_string(s.sgm_p1) +
         " p2=" + std::to_string(s.sgm_p2);
  }
  return m;
}

Sweep::Sweep(const Grid& grid, const rtl::Cyclone2Device& device) : grid_(grid), device_(device) {
  if (grid.windows.empty() || grid.disparities.empty() || grid.modes.empty() || grid.bm_variants.empty() ||
      grid.sad_variants.empty())
    throw stereo::ConfigError("the sweep needs at least one mode, window and disparity count");
  if (!(grid.clock_mhz > 0.0) || !(grid.target_fps > 0.0))
    throw stereo::ConfigError("--clock-mhz and --target-fps must be positive");
  if (grid_.max_width == 0) grid_.max_width = grid.width;
  for (stereo::Mode mode : grid.modes) {
    const int variants = static_cast<int>(mode == stereo::Mode::kOpenCvBm ? grid.bm_variants.size()
                                                                         : grid.sad_variants.size());
    for (int v = 0; v < variants; ++v)
      for (int w : grid.windows)
        for (int d : grid.disparities)
          if (grid.parallel_units.empty()) addPoint(mode, v, variants, w, d, d);
          else
            for (int p : grid.parallel_units) addPoint(mode, v, variants, w, d, p);
  }
  if (points_.empty())
    throw stereo::ConfigError("no point of the sweep is a valid design (" + skipped_.front() + ")");
}

void Sweep::addPoint(stereo::Mode mode, int variant, int variants, int w, int d, int p) {
  stereo::PipelineConfig config;
  // The SAD mode's variant brings every matching stage; the point's window and disparities replace its own.
  if (mode != stereo::Mode::kOpenCvBm) config.sad = grid_.sad_variants[static_cast<std::size_t>(variant)];
  config.sad.window = w;
  config.sad.disparities = d;
  config.parallel_units = p;
  config.max_width = grid_.max_width;
  if (mode == stereo::Mode::kOpenCvBm) {
    config.mode = mode;
    config.bm = grid_.bm_variants[static_cast<std::size_t>(variant)];
    config.bm.sad = config.sad;
  }
  Point pt;
  pt.config = config;
  pt.variant = variant;
  pt.variants = variants;
  try {
    config.validate();
    config.validateFrame(grid_.width, grid_.height);
  } catch (const stereo::ConfigError& e) {
    skipped_.push_back(pt.label() + ": " + e.what());
    return;
  }
  // sc_gen_unique_name keeps names apart when several sweeps share a process (the tests).
  tops_.push_back(std::make_unique<rtl::StereoTop>(sc_core::sc_gen_unique_name("dse_point"), config));
  pt.cycles_per_frame = rtl::Timing::cyclesPerFrame(config, grid_.width, grid_.height);
  pt.steady_state_cycles = rtl::Timing::steadyStateCyclesPerFrame(config, grid_.width, grid_.height);
  pt.fps = tb::framesPerSecond(grid_.clock_mhz, pt.steady_state_cycles);
  pt.resources = tops_.back()->estimate().total;
  pt.fit = rtl::Cyclone2::fit(pt.resources, device_);
  points_.push_back(pt);
}

Sweep::~Sweep() = default;

const char* rankName(Rank rank) { return rank == Rank::kDense ? "dense" : "bad1"; }

std::optional<double> Sweep::accuracy(const Point& p) const {
  return grid_.rank == Rank::kDense ? p.bad1_dense : p.bad1;
}

bool Sweep::byAccuracy() const {
  bool any = false;
  for (const Point& p : points_) {
    if (!candidate(p)) continue;
    if (!accuracy(p)) return false;
    any = true;
  }
  return any;
}

void Sweep::markParetoFront() {
  const bool by_accuracy = byAccuracy();
  const auto dominates = [&](const Point& a, const Point& b) {
    const long long la = a.resources.logic_elements, lb = b.resources.logic_elements;
    if (by_accuracy) {
      const double ea = *accuracy(a), eb = *accuracy(b);
      return la <= lb && ea <= eb && (la < lb || ea < eb);
    }
    return la <= lb && a.fps >= b.fps && (la < lb || a.fps > b.fps);
  };
  for (Point& p : points_)
    p.pareto = candidate(p) && std::none_of(points_.begin(), points_.end(), [&](const Point& q) {
                 return candidate(q) && dominates(q, p);
               });
}

std::optional<std::size_t> Sweep::chosen() const {
  const bool by_accuracy = byAccuracy();
  const auto key = [&](const Point& p) {
    const double bad1 = accuracy(p).value_or(0.0);
    const long long le = p.resources.logic_elements;
    const int m4k = p.resources.m4k_blocks;
    // Cheapest under a bound, or most accurate; the tuple compares lexicographically.
    if (grid_.max_bad1 || !by_accuracy) return std::make_tuple(0.0, le, m4k, bad1);
    return std::make_tuple(bad1, le, m4k, 0.0);
  };
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const Point& p = points_[i];
    if (!candidate(p)) continue;
    if (grid_.max_bad1 && !(accuracy(p) && *accuracy(p) <= *grid_.max_bad1)) continue;
    if (!best || key(p) < key(points_[*best])) best = i;
  }
  return best;
}

std::vector<std::size_t> samplePoints(std::size_t n, std::size_t count) {
  std::vector<std::size_t> picked;
  if (n == 0 || count == 0) return picked;
  if (count >= n) {
    for (std::size_t i = 0; i < n; ++i) picked.push_back(i);
    return picked;
  }
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = count == 1 ? 0 : (k * (n - 1) + (count - 1) / 2) / (count - 1);
    if (picked.empty() || picked.back() != i) picked.push_back(i);
  }
  return picked;
}

}  // namespace dse
