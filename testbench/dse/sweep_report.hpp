// The sweep's outputs: sweep.csv (one row per point), sweep.md (the table, the Pareto front, the cheapest
// point meeting the target on the device) and sweep.png (fps against logic elements, coloured by accuracy).
#pragma once

#include <string>

#include "sweep.hpp"

namespace dse {

// What the outputs say about where the numbers came from.
struct ReportContext {
  std::string scene;  // the scene bad1 was measured on ("" = none)
  std::string command;
};

void writeCsv(const std::string& path, const Sweep& sweep);
void writeMarkdown(const std::string& path, const Sweep& sweep, const ReportContext& context);
// Throws stereo::InputError when the image cannot be written.
void writePlot(const std::string& path, const Sweep& sweep);

}  // namespace dse
