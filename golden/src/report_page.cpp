#include "golden/report_page.hpp"

#include <cstdio>
#include <fstream>
#include <utility>

#include "stereo/cli.hpp"
#include "stereo/disparity_pictures.hpp"
#include "stereo/errors.hpp"
#include "stereo/html_page.hpp"

namespace golden {

std::vector<std::string> writePicturesAndPage(stereo::OutputStage& stage, const GoldenPage& in) {
  stereo::RunPictures p;
  p.left = in.left;
  p.map = in.map;
  p.map_title = "golden model";
  p.truth = in.truth;
  p.stereobm = in.stereobm;
  p.stereosgbm = in.stereosgbm;
  p.disparities = in.disparities;
  const std::vector<stereo::PictureFile> pictures = stereo::writeRunPictures(stage, p);

  stereo::HtmlPage page("stereo_golden report");
  page.heading("Command");
  page.preformatted(in.command_line);
  page.heading("Summary");
  page.paragraph(in.summary);
  const auto seconds = [](double s) {
    char t[32];
    std::snprintf(t, sizeof t, "%.3f s", s);
    return std::string(t);
  };
  std::vector<std::pair<std::string, std::string>> facts = {{"golden model", seconds(in.golden_seconds)}};
  if (in.stereobm) facts.push_back({"cv::StereoBM", seconds(in.stereobm_seconds) + ", " + in.stereobm_params});
  if (in.stereosgbm)
    facts.push_back({"cv::StereoSGBM", seconds(in.stereosgbm_seconds) + ", " + in.stereosgbm_params});
  page.facts(facts);
  page.heading("Pictures");
  std::vector<stereo::HtmlPage::Picture> shown;
  for (const stereo::PictureFile& f : pictures) shown.push_back({f.file, f.caption});
  page.pictures(shown);
  page.paragraph("Every disparity picture uses one colour scale (the ground truth's range when given, else 0 .. D-1).");
  page.heading("Accuracy against the ground truth");
  if (in.golden_metrics) {
    std::vector<std::pair<std::string, stereo::Metrics>> rows = {{"golden model", *in.golden_metrics}};
    if (in.stereobm_metrics) rows.push_back({"cv::StereoBM", *in.stereobm_metrics});
    if (in.stereosgbm_metrics) rows.push_back({"cv::StereoSGBM", *in.stereosgbm_metrics});
    page.accuracy(rows);
  } else {
    page.paragraph("no ground truth given (--gt), so no accuracy figures");
  }
  page.heading("Warnings");
  page.warnings(in.warnings);
  std::vector<std::string> names;
  for (const stereo::PictureFile& f : pictures) names.push_back(f.file);
  names.push_back("report.html");
  page.heading("Files");
  std::string list;
  for (const std::string& f : in.other_files) list += (list.empty() ? "" : ", ") + f;
  for (const std::string& f : names) list += (list.empty() ? "" : ", ") + f;
  page.paragraph(list);
  const std::string path = stage.stage("report.html");
  std::ofstream out(path);
  out << page.str();
  out.close();
  if (!out) throw stereo::InputError("cannot write '" + path + "'");
  return names;
}

}  // namespace golden
