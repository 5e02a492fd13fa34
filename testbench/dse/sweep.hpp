// Design-space sweep: the pipeline elaborated for every point of a mode x matching options x window x
// disparities x parallel-units grid, each point's cycle budget from the model's formulas (rtl_model/timing.hpp)
// and its Cyclone II resources from the elaborated blocks (StereoTop::estimate()); among the points that meet the
// frame-rate target and fit the device, the Pareto front over (LEs, bad1) and the chosen point.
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

// What "most accurate" means. kDense: bad1 over every known ground-truth pixel, a pixel without an output (outside
// the valid region, or rejected by a check) counted as wrong: 1 - coverage x (1 - bad1), so a check that throws
// pixels away gains only what it removes of the wrong ones. kBad1: bad1 over the pixels with an output alone
// (blind to what a check rejects; read it with coverage).
enum class Rank { kDense, kBad1 };
const char* rankName(Rank rank);  // "dense", "bad1"

struct Grid {
  std::vector<int> windows, disparities, parallel_units;  // parallel_units empty: P = D for each D
  std::vector<stereo::Mode> modes{stereo::Mode::kSad};
  // The OpenCV mode's option combinations (their sad member is not read): one point per variant and window,
  // disparities and P in that mode.
  std::vector<stereo::BmConfig> bm_variants{stereo::BmConfig{}};
  // The SAD mode's matching stages: one point per variant; every field but window and disparities (which the
  // point's own replace) is the point's.
  std::vector<stereo::SadConfig> sad_variants{stereo::SadConfig{}};
  int width = 640;       // frame size the cycle budget is computed for
  int height = 480;
  int max_width = stereo::PipelineConfig{}.max_width;  // line-buffer depth of the designs (stereo_tb's default)
  double clock_mhz = 50.0;
  double target_fps = 50.0;
  std::optional<double> max_bad1;  // the cheapest point at least this accurate (by `rank`) is chosen
  Rank rank = Rank::kDense;
  std::optional<double> min_coverage;  // points with less coverage are neither chosen nor on the Pareto front
};

struct Point {
  stereo::PipelineConfig config;
  long long cycles_per_frame = 0;     // Timing::cyclesPerFrame: one frame on an idle pipeline
  long long steady_state_cycles = 0;  // Timing::steadyStateCyclesPerFrame: frames back to back
  double fps = 0.0;                   // clock / steady-state cycles
  rtl::Resources resources;           // StereoTop::estimate().total
  rtl::DeviceFit fit;
  int variant = 0;                    // index into the mode's variants (Grid::sad_variants or bm_variants)
  int variants = 1;                   // how many the grid has in this point's mode (for the label)
  // The golden model on the scenes (each the mean over them), when given; fractions. bad1 over the pixels with
  // an output, coverage = pixels with an output / known ground-truth pixels, bad1_dense = 1 - coverage x
  // (1 - bad1) per scene (Rank::kDense).
  std::optional<double> bad1, coverage, bad1_dense;
  std::optional<long long> simulated_cycles_per_frame;  // from a stereo_tb run, for the sampled points
  std::optional<long long> simulated_steady_state_cycles;
  bool pareto = false;

  bool meetsTarget(double target_fps) const { return fps >= target_fps; }
  // "w9_d64_p32", with the stages that are on ("_census5", "_sgm-L-T_16_128", "_lr1", "_med3"); the OpenCV mode "bm_w21_d64_p32",
  // with "_v<k>" when the grid has several variants.
  std::string label() const;
  // The matching options beyond window and disparities: the SAD mode's stages ("cost=census c=5 lr=1
  // median=3 sgm=L+T p1=16 p2=128", "" for plain SAD), or BmConfig::describe().
  std::string matching() const;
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
  // A point is eligible when it meets the frame-rate target and fits the device.
  bool eligible(const Point& p) const { return p.meetsTarget(grid_.target_fps) && p.fit.fits; }
  // A measured coverage under grid().min_coverage.
  bool belowMinCoverage(const Point& p) const {
    return grid_.min_coverage && p.coverage && *p.coverage < *grid_.min_coverage;
  }
  // Eligible and not below the coverage floor: the points the front and the choice are made of.
  bool candidate(const Point& p) const { return eligible(p) && !belowMinCoverage(p); }
  // The accuracy the sweep ranks by (grid().rank): bad1_dense or bad1; nullopt when not measured.
  std::optional<double> accuracy(const Point& p) const;
  // True when every candidate has an accuracy (a scene was given).
  bool byAccuracy() const;
  // Marks each candidate that no other candidate dominates: fewer or equal LEs and lower or equal accuracy
  // (byAccuracy()), else higher or equal fps, and better in one. Other points are never on it.
  void markParetoFront();
  // The answer, among the candidates: with grid().max_bad1 the cheapest (fewest LEs, then M4K, then accuracy)
  // with accuracy at most that; else, byAccuracy(), the most accurate (lowest accuracy value; ties: fewest LEs,
  // then M4K); else the cheapest.
  std::optional<std::size_t> chosen() const;

 private:
  void addPoint(stereo::Mode mode, int variant, int variants, int w, int d, int p);

  Grid grid_;
  rtl::Cyclone2Device device_;
  std::vector<std::unique_ptr<rtl::StereoTop>> tops_;
  std::vector<Point> points_;
  std::vector<std::string> skipped_;
};

// Points to check by simulation: `count` indices spread evenly over [0, n), first and last included.
std::vector<std::size_t> samplePoints(std::size_t n, std::size_t count);

}  // namespace dse
