// sweep.csv, sweep.md and sweep.png from a finished sweep.
#include "sweep_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "stereo/errors.hpp"

namespace dse {

namespace {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// 68416 -> "68,416"
std::string grouped(long long v) {
  std::string digits = std::to_string(v < 0 ? -v : v);
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return v < 0 ? "-" + out : out;
}

std::ofstream openText(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw stereo::InputError("cannot write '" + path + "'");
  return out;
}

}  // namespace

// matching holds no comma (space-separated name=value pairs), so no cell needs quoting.
void writeCsv(const std::string& path, const Sweep& sweep) {
  std::ofstream out = openText(path);
  out << "window,disparities,parallel_units,max_width,width,height,cycles_per_frame,steady_state_cycles,fps,"
         "meets_target,logic_elements,logic_elements_packed_min,registers,m4k_blocks,memory_bits,multipliers,"
         "le_utilisation,m4k_utilisation,fits,pareto,bad1,coverage,bad1_dense,below_min_coverage,"
         "simulated_cycles_per_frame,"
         "simulated_steady_state_cycles,mode,matching,chosen\n";
  const Grid& g = sweep.grid();
  const std::optional<std::size_t> chosen = sweep.chosen();
  for (std::size_t i = 0; i < sweep.points().size(); ++i) {
    const Point& p = sweep.points()[i];
    const rtl::Resources& r = p.resources;
    out << p.config.sad.window << ',' << p.config.sad.disparities << ',' << p.config.parallel_units << ','
        << p.config.max_width << ',' << g.width << ',' << g.height << ',' << p.cycles_per_frame << ','
        << p.steady_state_cycles << ',' << fixed(p.fps, 3) << ',' << p.meetsTarget(g.target_fps) << ','
        << r.logic_elements << ',' << r.packedLowerBound() << ',' << r.registers << ',' << r.m4k_blocks << ','
        << r.memory_bits << ',' << r.multipliers << ',' << fixed(p.fit.le_utilisation, 4) << ','
        << fixed(p.fit.m4k_utilisation, 4) << ',' << p.fit.fits << ',' << p.pareto << ','
        << (p.bad1 ? fixed(*p.bad1, 5) : "") << ',' << (p.coverage ? fixed(*p.coverage, 5) : "") << ','
        << (p.bad1_dense ? fixed(*p.bad1_dense, 5) : "") << ',' << sweep.belowMinCoverage(p) << ','
        << (p.simulated_cycles_per_frame ? std::to_string(*p.simulated_cycles_per_frame) : "") << ','
        << (p.simulated_steady_state_cycles ? std::to_string(*p.simulated_steady_state_cycles) : "") << ','
        << (p.config.openCvMode() ? "opencv-bm" : "sad") << ',' << p.matching() << ',' << (chosen == i) << '\n';
  }
}

// "bad1 7.64 %, coverage 76.20 %, dense bad1 29.62 %", "" when not measured.
std::string accuracyText(const Point& p) {
  if (!p.bad1) return "";
  return "bad1 " + fixed(100.0 * *p.bad1, 2) + " %, coverage " + fixed(100.0 * p.coverage.value_or(0.0), 2) +
         " %, dense bad1 " + fixed(100.0 * p.bad1_dense.value_or(1.0), 2) + " %";
}

std::string pointDescription(const Point& p) {
  // The point in the canonical form every tool names a configuration in (stereo::PipelineConfig::describe()).
  std::string s = p.config.describe();
  s += ": " + grouped(p.resources.logic_elements) + " LEs (" + fixed(100.0 * p.fit.le_utilisation, 1) +
       " % of the device), " + std::to_string(p.resources.m4k_blocks) + " M4K, " + fixed(p.fps, 1) + " fps";
  if (p.bad1) s += ", " + accuracyText(p);
  return s;
}

// "dense bad1" / "bad1": the measure Sweep::accuracy ranks by.
std::string rankMeasure(const Grid& g) { return g.rank == Rank::kDense ? "dense bad1" : "bad1"; }

std::string headline(const Sweep& sweep) {
  const Grid& g = sweep.grid();
  const std::string target = fixed(g.target_fps, 1) + " fps on " + sweep.device().name;
  std::string bound = g.max_bad1 ? " with " + rankMeasure(g) + " <= " + fixed(100.0 * *g.max_bad1, 2) + " %" : "";
  if (g.min_coverage) bound += (bound.empty() ? " with" : " and") + std::string(" coverage >= ") +
                               fixed(100.0 * *g.min_coverage, 2) + " %";
  const auto best = sweep.chosen();
  if (!best) return "No point meets " + fixed(g.target_fps, 1) + " fps and fits " + sweep.device().name + bound;
  const std::string rule = g.max_bad1            ? "Cheapest point meeting " + target + bound
                           : sweep.byAccuracy() ? "Most accurate point (" + rankMeasure(g) + ") meeting " + target + bound
                                                : "Cheapest point meeting " + target + " (no scene: accuracy not measured)";
  return rule + ": " + pointDescription(sweep.points()[*best]);
}

void writeMarkdown(const std::string& path, const Sweep& sweep, const ReportContext& context) {
  const Grid& g = sweep.grid();
  const rtl::Cyclone2Device& dev = sweep.device();
  std::ostringstream md;
  md << "# Design-space sweep\n\n";
  md << g.width << " x " << g.height << " frames, line buffers for " << sweep.points().front().config.max_width
     << " pixels, " << fixed(g.clock_mhz, 1) << " MHz clock, target " << fixed(g.target_fps, 1) << " fps, device "
     << dev.name << " (" << grouped(dev.logic_elements) << " LEs, " << dev.m4k_blocks << " M4K, "
     << grouped(dev.ram_bits) << " RAM bits, " << dev.multipliers << " multipliers).";
  if (!context.scenes.empty()) {
    md << " bad1, coverage and dense bad1 measured by the golden model" << (context.scenes.size() > 1 ? " (mean over the scenes)" : "") << " on";
    for (const std::string& scene : context.scenes) md << " `" << scene << "`";
    md << ".";
  }
  md << "\n\n";
  if (!context.command.empty()) {
    md << "Command: `" << context.command << "`";
    if (!context.shards_of.empty()) md << ", joining the shards of `" << context.shards_of << "`";
    md << "\n\n";
  }

  md << "**" << headline(sweep) << ".**\n\n";
  md << "| mode | w | D | P | cycles/frame | fps | target | LEs | LE % | registers | M4K | mult | fits | bad1 | "
        "coverage | dense bad1 | Pareto | chosen | simulated |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const std::optional<std::size_t> chosen = sweep.chosen();
  for (std::size_t i = 0; i < sweep.points().size(); ++i) {
    const Point& p = sweep.points()[i];
    const rtl::Resources& r = p.resources;
    std::string sim;
    if (p.simulated_cycles_per_frame)
      sim = *p.simulated_cycles_per_frame == p.cycles_per_frame &&
                    p.simulated_steady_state_cycles == p.steady_state_cycles
                ? "= formula"
                : "**differs: " + grouped(*p.simulated_cycles_per_frame) + "**";
    md << "| " << (p.config.openCvMode() ? "opencv-bm" + (p.variants > 1 ? " v" + std::to_string(p.variant) : "")
                                         : p.matching().empty() ? std::string("sad") : "sad " + p.matching())
       << " | " << p.config.sad.window << " | " << p.config.sad.disparities << " | " << p.config.parallel_units
       << " | " << grouped(p.cycles_per_frame) << " | " << fixed(p.fps, 1) << " | "
       << (p.meetsTarget(g.target_fps) ? "met" : "missed") << " | " << grouped(r.logic_elements) << " | "
       << fixed(100.0 * p.fit.le_utilisation, 1) << " | " << grouped(r.registers) << " | " << r.m4k_blocks
       << " | " << r.multipliers << " | " << (p.fit.fits ? "yes" : "no") << " | "
       << (p.bad1 ? fixed(100.0 * *p.bad1, 2) + " %" : "-") << " | "
       << (p.coverage ? fixed(100.0 * *p.coverage, 2) + " %" + (sweep.belowMinCoverage(p) ? " (below floor)" : "")
                      : "-")
       << " | " << (p.bad1_dense ? fixed(100.0 * *p.bad1_dense, 2) + " %" : "-") << " | " << (p.pareto ? "yes" : "")
       << " | "
       << (chosen == i ? "**chosen**" : "") << " | " << sim << " |\n";
  }
  md << "\n";
  if (sweep.grid().bm_variants.size() > 1 &&
      std::any_of(sweep.points().begin(), sweep.points().end(), [](const Point& p) { return p.config.openCvMode(); })) {
    md << "OpenCV-mode variants:\n\n";
    for (std::size_t v = 0; v < sweep.grid().bm_variants.size(); ++v) {
      stereo::BmConfig bm = sweep.grid().bm_variants[v];
      md << "- v" << v << ": " << bm.describe() << "\n";
    }
    md << "\n";
  }
  md << "- cycles/frame: one frame on an idle pipeline, first input to last output (`rtl::Timing::cyclesPerFrame`);"
        " fps = clock / steady-state cycles per frame (D / P cycles per pixel, frames back to back).\n";
  md << "- LEs, registers, M4K, multipliers: `StereoTop::estimate()` of the point's elaborated model "
        "(docs/architecture.md, \"Resource estimate\"). Estimates, not a Quartus fit: LEs count every "
        "register-only LE unpacked (an upper estimate; sweep.csv's logic_elements_packed_min is the bound with "
        "perfect register packing); fits = every resource within the device's capacity.\n";
  const std::string floor =
      g.min_coverage ? " and have at least the --min-coverage of " + fixed(100.0 * *g.min_coverage, 2) + " %" : "";
  md << "- Pareto: among the points that meet the target, fit the device" << floor
     << ", no other has at most its LEs and "
     << (sweep.byAccuracy() ? "at most its " + rankMeasure(g) : "at least its fps (no accuracy measured)")
     << ", and is better in one of them.\n";
  md << "- chosen: among the same points, "
     << (g.max_bad1 ? "the cheapest (fewest LEs, then M4K) with " + rankMeasure(g) + " at most the bound"
                    : sweep.byAccuracy() ? "the most accurate (lowest " + rankMeasure(g) + "; ties: fewest LEs, then M4K)"
                                         : "the cheapest (fewest LEs, then M4K)")
     << ".\n";
  md << "- bad1: the share of the pixels with an output (a valid estimate) more than 1 px from the ground truth; "
        "coverage: the share of the known ground-truth pixels with an output; dense bad1: the share of the known "
        "ground-truth pixels that are more than 1 px off or have no output, 1 - coverage x (1 - bad1) on each "
        "scene. Each the mean over the scenes, over all known ground-truth pixels (no mask). A check that rejects pixels lowers "
        "bad1 and coverage together; dense bad1 falls only by the wrong pixels it removes.";
  if (g.min_coverage) md << " \"(below floor)\": coverage under --min-coverage, so neither chosen nor on the front.";
  md << "\n";
  md << "- simulated: a `stereo_tb` run of that point at the same frame size (two frames back to back); "
        "\"= formula\" when its measured cycles per frame and steady-state cycles equal the formulas'.\n";
  if (!sweep.skipped().empty()) {
    md << "\nSkipped (not a valid design):\n\n";
    for (const std::string& s : sweep.skipped()) md << "- " << s << "\n";
  }
  std::ofstream out = openText(path);
  out << md.str();
}

namespace {

// The smallest 1, 2 or 5 x 10^k step giving at most `ticks` intervals over [0, max].
double niceStep(double max, int ticks) {
  const double raw = max / ticks;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) return m * magnitude;
  return 10.0 * magnitude;
}

void dashedLine(cv::Mat& img, cv::Point a, cv::Point b, const cv::Scalar& colour) {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  constexpr double kDash = 8.0;
  for (double s = 0.0; s < length; s += 2 * kDash) {
    const auto along = [&](double t) {
      return cv::Point(a.x + static_cast<int>((b.x - a.x) * t / length),
                       a.y + static_cast<int>((b.y - a.y) * t / length));
    };
    cv::line(img, along(s), along(std::min(s + kDash, length)), colour, 2, cv::LINE_AA);
  }
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45,
          const cv::Scalar& colour = cv::Scalar(30, 30, 30)) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

std::string shortCount(double v) {
  if (v >= 1000.0) return fixed(v / 1000.0, v >= 10000.0 || std::fmod(v, 1000.0) == 0.0 ? 0 : 1) + "k";
  return fixed(v, 0);
}

}  // namespace

void writePlot(const std::string& path, const Sweep& sweep) {
  const Grid& g = sweep.grid();
  const rtl::Cyclone2Device& dev = sweep.device();
  const std::vector<Point>& pts = sweep.points();
  const int width = 1000, height = 640;
  const int left = 80, right = 230, top = 50, bottom = 70;
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));

  // y: the ranked accuracy in % when the points carry it (lower is better), else fps; labels carry coverage.
  const bool by_accuracy = std::any_of(pts.begin(), pts.end(), [](const Point& p) { return p.bad1.has_value(); });
  const auto yOf = [&](const Point& p) {
    return by_accuracy ? 100.0 * sweep.accuracy(p).value_or(1.0) : p.fps;
  };
  const std::string y_name = rankMeasure(g) + " %";
  double max_le = static_cast<double>(dev.logic_elements), max_y = by_accuracy ? 0.0 : g.target_fps;
  for (const Point& p : pts) {
    max_le = std::max(max_le, static_cast<double>(p.resources.logic_elements));
    max_y = std::max(max_y, yOf(p));
  }
  if (by_accuracy && g.max_bad1) max_y = std::max(max_y, 100.0 * *g.max_bad1);
  max_y = std::max(max_y, 1e-3);
  const double x_step = niceStep(max_le * 1.05, 6), y_step = niceStep(max_y * 1.1, 6);
  const double x_max = std::ceil(max_le * 1.05 / x_step) * x_step, y_max = std::ceil(max_y * 1.1 / y_step) * y_step;
  const int plot_w = width - left - right, plot_h = height - top - bottom;
  const auto at = [&](double le, double y) {
    return cv::Point(left + static_cast<int>(std::lround(le / x_max * plot_w)),
                     top + plot_h - static_cast<int>(std::lround(y / y_max * plot_h)));
  };
  const auto centre = [&](const Point& p) { return at(static_cast<double>(p.resources.logic_elements), yOf(p)); };

  // Axes, grid and ticks.
  for (double x = 0.0; x <= x_max + 1e-9; x += x_step) {
    cv::line(img, at(x, 0), at(x, y_max), cv::Scalar(232, 232, 232), 1);
    text(img, shortCount(x), at(x, 0) + cv::Point(-12, 20));
  }
  for (double y = 0.0; y <= y_max + 1e-9; y += y_step) {
    cv::line(img, at(0, y), at(x_max, y), cv::Scalar(232, 232, 232), 1);
    text(img, fixed(y, y_step < 1.0 ? 1 : 0), at(0, y) + cv::Point(-45, 5));
  }
  cv::rectangle(img, at(0, y_max), at(x_max, 0), cv::Scalar(90, 90, 90), 1);
  text(img, "logic elements (estimate)", cv::Point(left + plot_w / 2 - 90, height - 25), 0.55);
  text(img, by_accuracy ? y_name : "fps", cv::Point(10, top - 6), 0.5);
  text(img,
       (by_accuracy ? rankMeasure(g) + " vs logic elements: " : std::string("fps vs logic elements: ")) +
           std::to_string(g.width) +
           "x" + std::to_string(g.height) + ", " + fixed(g.clock_mhz, 0) + " MHz, target " +
           fixed(g.target_fps, 0) + " fps, " + dev.name,
       cv::Point(left, 24), 0.6);

  // The device's capacity; the frame-rate target (fps axis) or the accuracy bound (bad1 axis).
  const cv::Scalar capacity_colour(40, 40, 200), target_colour(160, 90, 0);
  dashedLine(img, at(static_cast<double>(dev.logic_elements), 0), at(static_cast<double>(dev.logic_elements), y_max),
             capacity_colour);
  text(img, dev.name + " " + grouped(dev.logic_elements) + " LEs",
       at(static_cast<double>(dev.logic_elements), y_max) + cv::Point(-150, 16), 0.45, capacity_colour);
  if (!by_accuracy) {
    dashedLine(img, at(0, g.target_fps), at(x_max, g.target_fps), target_colour);
    text(img, "target " + fixed(g.target_fps, 0) + " fps", at(0, g.target_fps) + cv::Point(6, -6), 0.45,
         target_colour);
  } else if (g.max_bad1) {
    dashedLine(img, at(0, 100.0 * *g.max_bad1), at(x_max, 100.0 * *g.max_bad1), target_colour);
    text(img, "--max-bad1 " + fixed(100.0 * *g.max_bad1, 1) + " %", at(0, 100.0 * *g.max_bad1) + cv::Point(6, -6),
         0.45, target_colour);
  }

  // The points: filled = meets the target and fits, hollow grey = not; a ring = Pareto front; a red square =
  // the chosen point. Labels go where they overlap no marker and no other label: the chosen point's first, then
  // the front's, then the other eligible points'; a label with no free spot is left out (sweep.md lists all).
  const auto chosen = sweep.chosen();
  const cv::Scalar eligible_colour(200, 120, 0), other_colour(170, 170, 170), chosen_colour(30, 30, 220),
      floor_colour(0, 140, 230);
  std::vector<cv::Rect> taken;
  for (const Point& p : pts) {
    const cv::Point c = centre(p);
    taken.emplace_back(c.x - 12, c.y - 12, 24, 24);  // the marker and its ring
  }
  const cv::Rect plot_area(left, top, plot_w, plot_h);
  int unlabelled = 0;
  const auto placeLabel = [&](const std::string& label, cv::Point c, double scale, const cv::Scalar& colour) {
    int baseline = 0;
    const cv::Size size = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
    const cv::Point offsets[] = {{14, -6},  {14, 14},  {-14 - size.width, -6}, {-14 - size.width, 14},
                                 {-size.width / 2, -18}, {-size.width / 2, 30}, {14, -24}, {14, 32},
                                 {-14 - size.width, -24}, {-14 - size.width, 32}};
    for (const cv::Point& o : offsets) {
      const cv::Rect box(c.x + o.x, c.y + o.y - size.height, size.width, size.height + baseline);
      const bool inside = (box & plot_area) == box;
      const bool clear =
          std::none_of(taken.begin(), taken.end(), [&](const cv::Rect& r) { return (r & box).area() > 0; });
      if (inside && clear) {
        taken.push_back(box);
        text(img, label, c + o, scale, colour);
        return;
      }
    }
    ++unlabelled;
  };
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Point& p = pts[i];
    const cv::Point c = centre(p);
    if (sweep.candidate(p)) cv::circle(img, c, 7, eligible_colour, cv::FILLED, cv::LINE_AA);
    else if (sweep.eligible(p)) cv::circle(img, c, 6, floor_colour, 2, cv::LINE_AA);  // below --min-coverage
    else cv::circle(img, c, 6, other_colour, 2, cv::LINE_AA);
    if (p.pareto) cv::circle(img, c, 11, cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
    if (chosen && *chosen == i) cv::rectangle(img, c - cv::Point(15, 15), c + cv::Point(15, 15), chosen_colour, 2);
  }
  const auto shortLabel = [](const Point& p) {
    const stereo::SadConfig& s = p.config.sad;
    std::string stages;
    if (!p.config.openCvMode()) {
      if (s.census()) stages += " c" + std::to_string(s.census_window);
      if (s.lrCheck()) stages += " lr" + std::to_string(s.lr_check);
      if (s.medianFilter()) stages += " m3";
      if (s.holeFill()) stages += " fill";
    } else if (p.variants > 1) {
      stages = " v" + std::to_string(p.variant);
    }
    const std::string coverage = p.coverage ? " cov " + fixed(100.0 * *p.coverage, 0) + "%" : "";
    return std::string(p.config.openCvMode() ? "bm " : "") + "w" + std::to_string(s.window) + " D" +
           std::to_string(s.disparities) + " P" + std::to_string(p.config.parallel_units) + stages + coverage;
  };
  if (chosen) placeLabel("chosen: " + shortLabel(pts[*chosen]), centre(pts[*chosen]), 0.45, chosen_colour);
  for (int pass = 0; pass < 3; ++pass)
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Point& p = pts[i];
      if (chosen && *chosen == i) continue;
      const int rank = p.pareto ? 0 : sweep.candidate(p) ? 1 : 2;
      if (rank == pass) placeLabel(shortLabel(p), centre(p), 0.38, cv::Scalar(30, 30, 30));
    }

  // Legend.
  const int lx = width - right + 25;
  int ly = top + 10;
  cv::circle(img, cv::Point(lx + 9, ly), 7, eligible_colour, cv::FILLED, cv::LINE_AA);
  text(img, "meets target, fits", cv::Point(lx + 28, ly + 5), 0.42);
  ly += 28;
  cv::circle(img, cv::Point(lx + 9, ly), 6, other_colour, 2, cv::LINE_AA);
  text(img, "misses target or", cv::Point(lx + 28, ly), 0.42);
  text(img, "does not fit", cv::Point(lx + 28, ly + 15), 0.42);
  ly += 38;
  if (g.min_coverage) {
    cv::circle(img, cv::Point(lx + 9, ly), 6, floor_colour, 2, cv::LINE_AA);
    text(img, "coverage below", cv::Point(lx + 28, ly), 0.42);
    text(img, "--min-coverage " + fixed(100.0 * *g.min_coverage, 0) + " %", cv::Point(lx + 28, ly + 15), 0.42);
    ly += 38;
  }
  cv::circle(img, cv::Point(lx + 9, ly), 11, cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
  text(img, by_accuracy ? "Pareto (LEs, " + rankMeasure(g) + ")" : std::string("Pareto (LEs, fps)"),
       cv::Point(lx + 28, ly + 5), 0.42);
  ly += 34;
  cv::rectangle(img, cv::Point(lx - 6, ly - 15), cv::Point(lx + 24, ly + 15), chosen_colour, 2);
  text(img, by_accuracy && !g.max_bad1 ? "chosen: most" : "chosen: cheapest", cv::Point(lx + 30, ly - 2), 0.42);
  text(img, by_accuracy && !g.max_bad1 ? "accurate eligible" : "eligible", cv::Point(lx + 30, ly + 14), 0.42);
  ly += 40;
  if (by_accuracy) {
    text(img, g.rank == Rank::kDense ? "dense bad1: no output" : "bad1: pixels with an", cv::Point(lx - 6, ly), 0.42);
    text(img, g.rank == Rank::kDense ? "counted as wrong" : "output only", cv::Point(lx - 6, ly + 15), 0.42);
    text(img, "cov: coverage", cv::Point(lx - 6, ly + 30), 0.42);
    ly += 52;
  }
  if (unlabelled > 0) {
    text(img, std::to_string(unlabelled) + " point(s) unlabelled", cv::Point(lx - 6, ly), 0.42);
    text(img, "(no free space): sweep.md", cv::Point(lx - 6, ly + 15), 0.42);
  }

  if (!cv::imwrite(path, img)) throw stereo::InputError("cannot write '" + path + "'");
}

}  // namespace dse
