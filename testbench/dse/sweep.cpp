// The sweep: elaboration of every grid point, its formulas and estimate, the Pareto front, the cheapest fit.
#include "sweep.hpp"

#include <algorithm>
#include <tuple>

#include "report.hpp"
#include "timing.hpp"

namespace dse {

std::string Point::label() const {
  return "w" + std::to_string(config.sad.window) + "_d" + std::to_string(config.sad.disparities) + "_p" +
         std::to_string(config.parallel_units);
}

Sweep::Sweep(const Grid& grid, const rtl::Cyclone2Device& device) : grid_(grid), device_(device) {
  if (grid.windows.empty() || grid.disparities.empty() || grid.parallel_units.empty())
    throw stereo::ConfigError("the sweep needs at least one window, one disparity count and one unit count");
  if (!(grid.clock_mhz > 0.0) || !(grid.target_fps > 0.0))
    throw stereo::ConfigError("--clock-mhz and --target-fps must be positive");
  if (grid_.max_width == 0) grid_.max_width = grid.width;
  for (int w : grid.windows) {
    for (int d : grid.disparities) {
      for (int p : grid.parallel_units) {
        stereo::PipelineConfig config;
        config.sad.window = w;
        config.sad.disparities = d;
        config.parallel_units = p;
        config.max_width = grid_.max_width;
        try {
          config.validate();
          config.validateFrame(grid.width, grid.height);
        } catch (const stereo::ConfigError& e) {
          skipped_.push_back("w=" + std::to_string(w) + " D=" + std::to_string(d) + " P=" + std::to_string(p) +
                             ": " + e.what());
          continue;
        }
        // sc_gen_unique_name keeps names apart when several sweeps share a process (the tests).
        tops_.push_back(std::make_unique<rtl::StereoTop>(sc_core::sc_gen_unique_name("dse_point"), config));
        Point pt;
        pt.config = config;
        pt.cycles_per_frame = rtl::Timing::cyclesPerFrame(config, grid.width, grid.height);
        pt.steady_state_cycles = rtl::Timing::steadyStateCyclesPerFrame(config, grid.width, grid.height);
        pt.fps = tb::framesPerSecond(grid.clock_mhz, pt.steady_state_cycles);
        pt.resources = tops_.back()->estimate().total;
        pt.fit = rtl::Cyclone2::fit(pt.resources, device_);
        points_.push_back(pt);
      }
    }
  }
  if (points_.empty())
    throw stereo::ConfigError("no point of the sweep is a valid design (" + skipped_.front() + ")");
}

Sweep::~Sweep() = default;

void Sweep::markParetoFront() {
  const bool by_accuracy =
      std::all_of(points_.begin(), points_.end(), [](const Point& p) { return p.bad1.has_value(); });
  const auto dominates = [by_accuracy](const Point& a, const Point& b) {
    const bool no_worse = a.resources.logic_elements <= b.resources.logic_elements && a.fps >= b.fps &&
                          (!by_accuracy || *a.bad1 <= *b.bad1);
    const bool better = a.resources.logic_elements < b.resources.logic_elements || a.fps > b.fps ||
                        (by_accuracy && *a.bad1 < *b.bad1);
    return no_worse && better;
  };
  for (Point& p : points_)
    p.pareto = std::none_of(points_.begin(), points_.end(), [&](const Point& q) { return dominates(q, p); });
}

std::optional<std::size_t> Sweep::cheapestMeetingTarget() const {
  std::optional<std::size_t> best;
  const auto key = [](const Point& p) {
    return std::make_tuple(p.resources.logic_elements, p.resources.m4k_blocks, p.bad1.value_or(0.0));
  };
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const Point& p = points_[i];
    if (!p.meetsTarget(grid_.target_fps) || !p.fit.fits) continue;
    if (grid_.max_bad1 && !(p.bad1 && *p.bad1 <= *grid_.max_bad1)) continue;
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
