// The command-line options of the matching stages (census cost, left-right check, median, aggregation), shared by
// stereo_golden and stereo_tb so both tools take the same flags: --cost sad|census, --census-window c, --lr-check N,
// --median 3, --aggregation box|sgm, --sgm-paths L,TL,T,TR, --sgm-p1 N, --sgm-p2 N,
// --hole-fill.
// They fill the fields of stereo::SadConfig of the same names (stereo/sad_config.hpp), where their meaning is
// defined.
#pragma once

#include <string>

#include "stereo/sad_config.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace stereo {

struct MatchingOptions {
  std::string cost = "sad";
  int census_window = 5;
  int lr_check = SadConfig::kOff;
  int median = SadConfig::kOff;
  std::string aggregation = "box";
  std::string sgm_paths = sgmPathsName(SadConfig::kDefaultSgmPaths);
  int sgm_p1 = SadConfig::kDefaultSgmP1;
  int sgm_p2 = SadConfig::kDefaultSgmP2;
  bool hole_fill = false;
  // Set by addMatchingOptions; read by checkGiven.
  CLI::Option* cost_option = nullptr;
  CLI::Option* census_window_option = nullptr;
  CLI::Option* lr_check_option = nullptr;
  CLI::Option* median_option = nullptr;
  CLI::Option* aggregation_option = nullptr;
  CLI::Option* sgm_paths_option = nullptr;
  CLI::Option* sgm_p1_option = nullptr;
  CLI::Option* sgm_p2_option = nullptr;
  CLI::Option* hole_fill_option = nullptr;

  // After parsing, throws InputError (one line) for an option that would have no effect or does not apply:
  // --census-window without --cost census, --sgm-* without --aggregation sgm, and any of them with opencv_mode
  // (--mode opencv-bm).
  void checkGiven(bool opencv_mode) const;
  // Copies the settings into sad (its window and disparities untouched); sad.validate() then checks them.
  void applyTo(SadConfig& sad) const;
};

// Adds --cost, --census-window, --lr-check, --median, --aggregation, the --sgm-* options and --hole-fill (off / sad / box by
// default) to app, bound to options
// (which must outlive app's parse). Values are range-checked by SadConfig::validate (ConfigError), not here.
void addMatchingOptions(CLI::App& app, MatchingOptions& options);

}  // namespace stereo
