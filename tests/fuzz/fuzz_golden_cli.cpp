// Fuzz target: stereo_golden's real option set (golden::addToolOptions, the same call main makes) parsing an
// arbitrary command line, then the parameter checks the tool makes that need no image.
// Input: one argument per line ('\n' separates them; at most kMaxArguments). Contract: CLI11 refuses the line
// (CLI::ParseError, which the tool turns into exit status 2), a check throws ConfigError or InputError (also exit
// status 2), or the options hold what the tool needs: both images named, a usable matching configuration, and a
// mask or a ground-truth scale only with the ground truth (a mask's kind given, or read from its file name). Help
// requests count as accepted. Any other exception is a bug (the tool's exit status 3).
#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "fuzz_target.hpp"
#include "golden/opencv_sgbm.hpp"
#include "golden/tool_options.hpp"
#include "stereo/bm_config.hpp"
#include "stereo/config.hpp"
#include "stereo/errors.hpp"
#include "stereo/mode_options.hpp"

namespace stereo_fuzz {

namespace {

// Real command lines have a few dozen arguments; more only slows the fuzzer down.
constexpr std::size_t kMaxArguments = 64;

std::vector<std::string> splitArguments(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args{"stereo_golden"};
  std::string current;
  for (std::size_t i = 0; i < size && args.size() <= kMaxArguments; ++i) {
    if (data[i] == '\n') {
      args.push_back(current);
      current.clear();
    } else {
      current += static_cast<char>(data[i]);
    }
  }
  if (!current.empty() && args.size() <= kMaxArguments) args.push_back(current);
  return args;
}

}  // namespace

Outcome fuzzOne(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args = splitArguments(data, size);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());

  CLI::App app{"stereo_golden"};
  golden::ToolOptions options;
  golden::addToolOptions(app, options);
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::Success&) {
    return Outcome::kAccepted;  // --help: the tool prints the help and exits 0
  } catch (const CLI::ParseError&) {
    return Outcome::kRejected;
  }
  // The checks stereo_golden makes on the options alone (the frame size checks need the images).
  try {
    options.matching.checkGiven();
    options.stages.checkGiven(options.matching.openCv());
    stereo::SadConfig sad = options.sad;
    if (!options.matching.openCv()) options.stages.applyTo(sad);
    if (options.matching.openCv() && !options.window_given) sad.window = stereo::kOpenCvDefaultWindow;
    if (options.matching.openCv()) {
      options.matching.resolve(sad).validate();
    } else {
      sad.validate();
    }
    // cv::StereoSGBM's options: only with --with-opencv, then checked on a frame no block size reaches (the
    // check against the real frame needs the images).
    options.sgbm.checkGiven(options.with_opencv, "--with-opencv");
    if (options.with_opencv) golden::checkSgbmParams(options.sgbm.resolve(sad), cv::Size(1 << 20, 1 << 20));
  } catch (const stereo::ConfigError&) {
    return Outcome::kRejected;
  } catch (const stereo::InputError&) {
    return Outcome::kRejected;
  }
  const bool from_scene = !options.scene.dir.empty();
  require(from_scene ? app.count("--left") == 0 && app.count("--right") == 0
                     : app.count("--left") == 1 && app.count("--right") == 1,
          "both images are named exactly once, or a scene names them");
  require(from_scene || (!options.left.empty() && !options.right.empty()), "both image names are non-empty");
  require(options.mask.empty() || !options.gt.empty() || from_scene, "a mask comes with ground truth");
  require(options.mask_kind.empty() || !options.mask.empty(), "a mask kind comes with a mask");
  require(!options.gt_scale || !options.gt.empty() || from_scene, "a ground-truth scale comes with ground truth");
  require(options.stages.census_window_option->count() == 0 || options.stages.cost == "census",
          "a census window comes with the census cost");
  for (const CLI::Option* sgbm : options.sgbm.all)
    require(sgbm->count() == 0 || options.with_opencv, "an --sgbm-* option comes with --with-opencv");
  return Outcome::kAccepted;
}

}  // namespace stereo_fuzz
