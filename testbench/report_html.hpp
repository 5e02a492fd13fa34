// report.html: stereo_tb's report.json as one page for people, beside the pictures it shows (docs/report.md,
// "report.html"). Everything on the page is read from the report and the device; nothing is recomputed.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cyclone2.hpp"
#include "stereo/disparity_pictures.hpp"

namespace tb {

struct HtmlInputs {
  std::string command_line;                       // as the user typed it (stereo::commandLine)
  const nlohmann::json* report = nullptr;         // the run's report.json
  const rtl::Cyclone2Device* device = nullptr;    // the --device the resources are checked against
  std::vector<stereo::PictureFile> pictures;      // the pictures beside the page
  std::vector<std::string> files;                 // every file the run wrote (names inside the folder)
};

std::string reportHtml(const HtmlInputs& in);

// The warnings of a report.json (its "warnings" array of strings or of {"message": ...} objects; none if absent).
std::vector<std::string> reportWarnings(const nlohmann::json& report);

}  // namespace tb
