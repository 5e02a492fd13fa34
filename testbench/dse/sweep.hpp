// Design-space sweep: the pipeline elaborated for every point of a window x disparities x parallel-units grid,
// each point's cycle budget from the model's formulas (rtl_model/timing.hpp) and its Cyclone II resources from
// the elaborated blocks (StereoTop::estimate()), then the Pareto front and the cheapest point that meets the
// frame-rate target on the device.
//
// Elaboration without simulation: the StereoTops stay constructed (each under a unique name) for the life of
// the Sweep and sc_start is never called; SystemC allows any number of modules before the simulation starts,
// but a module cannot be destroyed and rebuilt under the same name (its processes outlive it).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cyclone2.hpp"
#include "resources.hpp"
#include "stereo/config.hpp"
#include "stereo_top.hpp"

namespace dse {

struct Grid {
  std::vector<int> windows, disparities, parallel_units;
  int width = 640;       // frame size the cycle budget is computed for
  int height = 480;
  int max_width = 0;     // line-buffer depth of the elaborated designs (0 = width)
  double clock_mhz = 50.0;
  double target_fps = 50.0;
  std::optional<double> max_bad1;  // accuracy bound for the cheapest point (needs bad1 on every point)
};

struct Point {
  stereo::PipelineConfig config;
  long long cycles_per_frame = 0;     // Timing::cyclesPerFrame: one frame on an idle pipeline
  long long steady_state_cycles = 0;  // Timing::steadyStateCyclesPerFrame: frames back to back
  double fps = 0.0;                   // clock / steady-state cycles
  rtl::Resources resources;           // StereoTop::estimate().total
  rtl::DeviceFit fit;
  std::optional<double> bad1;         // golden model on the scene, when one is given (fraction)
  std::optional<long long> simulated_cycles_per_frame;  // from a stereo_tb run, for the sampled points
  std::optional<long long> simulated_steady_state_cycles;
  bool pareto = false;

  bool meetsTarget(double target_fps) const { return fps >= target_fps; }
  // "w9_d64_p32"
  std::string label() const;
};

class Sweep {
 public:
  // Elaborates every valid grid point; combinations the design does not accept (P not dividing D, a frame
  // narrower than D + w, ...) are listed in skipped() with the reason. Throws stereo::ConfigError when the
  // grid is empty or holds no valid point.
  Sweep(const Grid& grid, const rtl::Cyclone2Device& device);
  ~Sweep();
  Sweep(const Sweep&) = delete;
  Sweep& operator=(const Sweep&) = delete;

  const Grid& grid() const { return grid_; }
  const rtl::Cyclone2Device& device() const { return device_; }
  std::vector<Point>& points() { return points_; }
  const std::vector<Point>& points() const { return points_; }
  const std::vector<std::string>& skipped() const { return skipped_; }
  // Marks each point not dominated by another (fewer or equal LEs, higher or equal fps, lower or equal bad1
  // when every point has one, and better in at least one).
  void markParetoFront();
  // The point with the fewest LEs (then fewest M4K, then lowest bad1) among those that meet the target, fit
  // the device and, with grid().max_bad1, are at least that accurate.
  std::optional<std::size_t> cheapestMeetingTarget() const;

 private:
  Grid grid_;
  rtl::Cyclone2Device device_;
  std::vector<std::unique_ptr<rtl::StereoTop>> tops_;
  std::vector<Point> points_;
  std::vector<std::string> skipped_;
};

// Points to check by simulation: `count` indices spread evenly over [0, n), first and last included.
std::vector<std::size_t> samplePoints(std::size_t n, std::size_t count);

}  // namespace dse
