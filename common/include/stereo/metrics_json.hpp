// The JSON form of stereo::Metrics, shared by every tool's report (stereo_tb's report.json, stereo_golden's
// --json). Header-only: the tools that include it link nlohmann_json themselves (stereo_eval does not).
#pragma once

#include <utility>

#include <nlohmann/json.hpp>

#include "stereo/metrics.hpp"

namespace stereo {

// Each field of stereo::Metrics under its report key, the one list both directions read.
struct MetricsFields {
  static constexpr std::pair<const char*, long long Metrics::*> kCounts[] = {
      {"region_pixels", &Metrics::region_pixels}, {"evaluated_pixels", &Metrics::evaluated_pixels}};
  static constexpr std::pair<const char*, double Metrics::*> kScores[] = {
      {"coverage", &Metrics::coverage}, {"bad05", &Metrics::bad05}, {"bad1", &Metrics::bad1},
      {"bad2", &Metrics::bad2},         {"bad3", &Metrics::bad3},   {"bad4", &Metrics::bad4},
      {"d1", &Metrics::d1},             {"avg_err", &Metrics::avg_err}, {"rms", &Metrics::rms}};
};

inline nlohmann::json toJson(const Metrics& m) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [key, field] : MetricsFields::kCounts) j[key] = m.*field;
  for (const auto& [key, field] : MetricsFields::kScores) j[key] = m.*field;
  return j;
}

// The inverse of toJson; a key the object lacks leaves its field 0 (a report written before the key existed).
inline Metrics metricsFromJson(const nlohmann::json& j) {
  Metrics m;
  for (const auto& [key, field] : MetricsFields::kCounts) m.*field = j.value(key, 0LL);
  for (const auto& [key, field] : MetricsFields::kScores) m.*field = j.value(key, 0.0);
  return m;
}

// {"all": ..., "mask": ...} (the mask's scores when there are any).
inline nlohmann::json toJson(const Scores& s) {
  nlohmann::json j = {{"all", toJson(s.all)}};
  if (s.masked) j["mask"] = toJson(*s.masked);
  return j;
}

}  // namespace stereo
