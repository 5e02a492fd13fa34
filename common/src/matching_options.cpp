// The matching options on a CLI::App (see stereo/matching_options.hpp).
#include "stereo/matching_options.hpp"

#include <string>

#include <CLI/CLI.hpp>

#include "stereo/cli.hpp"
#include "stereo/errors.hpp"

namespace stereo {

void addMatchingOptions(CLI::App& app, MatchingOptions& o) {
  o.cost_option = app.add_option("--cost", o.cost,
                                 "matching cost (--mode sad): sad = |L - R| of grey levels, census = Hamming "
                                 "distance of census vectors")
                      ->check(CLI::IsMember({"sad", "census"}))
                      ->capture_default_str();
  o.census_window_option =
      app.add_option("--census-window", o.census_window, "census window c (odd, 3..9; needs --cost census)")
          ->capture_default_str();
  o.lr_check_option = app.add_option("--lr-check", o.lr_check,
                                     "left-right consistency check: keep a pixel when |dR - dL| <= N (N >= 0; "
                                     "default off)");
  o.median_option =
      app.add_option("--median", o.median, "3: 3x3 median of the disparities after the check (default off)");
  o.aggregation_option =
      app.add_option("--aggregation", o.aggregation,
                     "cost aggregation (--mode sad): box = the window sum, sgm = semi-global matching along "
                     "--sgm-paths")
          ->check(CLI::IsMember({"box", "sgm"}))
          ->capture_default_str();
  o.sgm_paths_option = app.add_option("--sgm-paths", o.sgm_paths,
                                      "SGM paths: a comma-separated subset of L, TL, T, TR (or all)")
                           ->capture_default_str();
  o.sgm_p1_option =
      app.add_option("--sgm-p1", o.sgm_p1, "SGM penalty P1 for a disparity step of 1 (>= 0)")->capture_default_str();
  o.sgm_p2_option =
      app.add_option("--sgm-p2", o.sgm_p2, "SGM penalty P2 for a larger step (P1 < P2 <= 65535)")->capture_default_str();
  o.hole_fill_option = app.add_flag("--hole-fill", o.hole_fill,
                                    "last stage: an invalid pixel takes its valid left neighbour's disparity (the "
                                    "right margin too), the bottom margin rows the row above (default off)")
                           ->disable_flag_override();  // a flag: --hole-fill=2 is refused, not read as true
  for (CLI::Option* opt : {o.cost_option, o.census_window_option, o.lr_check_option, o.median_option,
                           o.aggregation_option, o.sgm_paths_option, o.sgm_p1_option, o.sgm_p2_option,
                           o.hole_fill_option})
    opt->group(cli::kMatching);
}

void MatchingOptions::checkGiven(bool opencv_mode) const {
  if (opencv_mode) {
    for (const CLI::Option* opt : {cost_option, census_window_option, lr_check_option, median_option,
                                   aggregation_option, sgm_paths_option, sgm_p1_option, sgm_p2_option,
                                   hole_fill_option})
      if (opt != nullptr && opt->count() > 0)
        throw InputError(opt->get_name() + " applies to --mode sad only" +
                         (opt == lr_check_option ? " (the OpenCV mode's left-right check is --disp12-max-diff)" : ""));
    return;
  }
  if (census_window_option != nullptr && census_window_option->count() > 0 && cost != "census")
    throw InputError("--census-window has no effect without --cost census");
  if (aggregation != "sgm")
    for (const CLI::Option* opt : {sgm_paths_option, sgm_p1_option, sgm_p2_option})
      if (opt != nullptr && opt->count() > 0)
        throw InputError(opt->get_name() + " has no effect without --aggregation sgm");
}

void MatchingOptions::applyTo(SadConfig& sad) const {
  // In SadConfig kOff (-1) means "not run"; given on the command line, -1 is as wrong as any other negative N.
  if (lr_check_option != nullptr && lr_check_option->count() > 0 && lr_check < 0)
    throw ConfigError("lr-check must be >= 0, got " + std::to_string(lr_check));
  if (median_option != nullptr && median_option->count() > 0 && median != SadConfig::kMedianSize)
    throw ConfigError("median must be " + std::to_string(SadConfig::kMedianSize) + " (a 3x3 median), got " +
                      std::to_string(median));
  sad.cost = cost == "census" ? CostFunction::kCensus : CostFunction::kSad;
  sad.census_window = census_window;
  sad.lr_check = lr_check;
  sad.median = median;
  sad.aggregation = aggregation == "sgm" ? Aggregation::kSgm : Aggregation::kBox;
  if (sad.sgm()) sad.sgm_paths = parseSgmPaths(sgm_paths);
  sad.sgm_p1 = sgm_p1;
  sad.sgm_p2 = sgm_p2;
  sad.hole_fill = hole_fill;
}

}  // namespace stereo
