// The JSON form of stereo::Metrics, shared by every tool's report (stereo_tb's report.json, stereo_golden's
// --json). Header-only: the tools that include it link nlohmann_json themselves (stereo_eval does not).
#pragma once

#include <nlohmann/json.hpp>

#include "stereo/metrics.hpp"

namespace stereo {

inline nlohmann::json toJson(const Metrics& m) {
  return {{"region_pixels", m.region_pixels}, {"evaluated_pixels", m.evaluated_pixels},
          {"coverage", m.coverage},           {"bad05", m.bad05},
          {"bad1", m.bad1},                   {"bad2", m.bad2},
          {"bad3", m.bad3},                   {"bad4", m.bad4},
          {"d1", m.d1},                       {"avg_err", m.avg_err},
          {"rms", m.rms}};
}

// {"all": ..., "mask": ...} (the mask's scores when there are any).
inline nlohmann::json toJson(const Scores& s) {
  nlohmann::json j = {{"all", toJson(s.all)}};
  if (s.masked) j["mask"] = toJson(*s.masked);
  return j;
}

}  // namespace stereo
