// The command-line options that choose the matching mode and cv::StereoBM's parameters, shared by stereo_golden
// and stereo_tb so both tools take the same flags under OpenCV's names.
#pragma once

#include <string>
#include <vector>

#include "stereo/bm_config.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace stereo {

inline constexpr const char* kModeSad = "sad";
inline constexpr const char* kModeOpenCvBm = "opencv-bm";
// cv::StereoBM's blockSize default: the window in opencv-bm mode when --window is not given.
inline constexpr int kOpenCvDefaultWindow = 21;

struct ModeOptions {
  std::string mode = kModeSad;
  std::string prefilter = "xsobel";
  BmConfig bm;  // its sad member is not read: resolve() takes the tools' own window and disparities
  std::vector<CLI::Option*> bm_options;

  bool openCv() const { return mode == kModeOpenCvBm; }
  // After parsing: throws InputError when a StereoBM option was given without --mode opencv-bm.
  void checkGiven() const;
  // The BmConfig of the command line, with the given matching window and disparities.
  BmConfig resolve(const SadConfig& sad) const;
};

// Adds --mode, --prefilter, --prefilter-cap, --prefilter-size, --texture-threshold, --uniqueness-ratio,
// --disp12-max-diff, --speckle-window-size and --speckle-range (defaults: cv::StereoBM::create()'s).
void addModeOptions(CLI::App& app, ModeOptions& options);

}  // namespace stereo
