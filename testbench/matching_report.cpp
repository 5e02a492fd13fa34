#include "matching_report.hpp"

#include "report.hpp"

namespace tb {

double lrRejectedFraction(const stereo::DisparityMap& map, const stereo::SadConfig& sad) {
  if (!sad.lrCheck()) return 0.0;
  const int m = sad.margin();
  long long region = 0, rejected = 0;
  for (int y = m; y < map.valid.rows - m; ++y)
    for (int x = sad.firstValidColumn(); x < map.valid.cols - m; ++x) {
      ++region;
      rejected += map.valid(y, x) == 0 ? 1 : 0;
    }
  return region > 0 ? static_cast<double>(rejected) / static_cast<double>(region) : 0.0;
}

void addMatchingReport(nlohmann::json& report, const stereo::PipelineConfig& config,
                       const std::optional<Accuracy>& accuracy) {
  const stereo::SadConfig& sad = config.sad;
  report["config"]["cost"] = sad.costName();
  report["config"]["census_window"] = sad.census_window;
  report["config"]["lr_check"] = sad.lr_check;
  report["config"]["median"] = sad.median;
  // Aggregation: written always (as stereo_golden does), the sgm_* keys read only with "sgm".
  report["config"]["aggregation"] = sad.aggregationName();
  report["config"]["sgm_paths"] = stereo::sgmPathsName(sad.sgm_paths);
  report["config"]["sgm_p1"] = sad.sgm_p1;
  report["config"]["sgm_p2"] = sad.sgm_p2;
  report["config"]["hole_fill"] = sad.hole_fill;
  if (accuracy && report.contains("accuracy")) report["accuracy"]["lr_rejected"] = accuracy->lr_rejected;
}

}  // namespace tb
