// Disparity, ground-truth and error pictures with their colour bar and legend, drawn with OpenCV's Hershey font.
#include "stereo/disparity_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "stereo/cli.hpp"
#include "stereo/errors.hpp"

namespace stereo {

namespace {

// Pictures shorter than this are enlarged so that a legible legend fits beside them.
constexpr int kMinPictureRows = 240;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kInk(25, 25, 25);
const cv::Scalar kPaper(255, 255, 255);
const cv::Vec3b kNoValue(0, 0, 0);
// Error bins (BGR): yellow, orange, red; blue for "ground truth known, no output".
const cv::Vec3b kErr2(0, 230, 255), kErr4(0, 140, 255), kErrOver4(0, 0, 220), kNoOutput(230, 120, 0);

// Text size and spacing for a picture of `rows` rows (after enlargement).
struct Style {
  double scale;
  int text_height;  // cap height of a line, pixels
  int pad;
};

Style styleFor(int rows) {
  Style s;
  s.scale = std::clamp(rows / 700.0, 0.45, 0.75);
  int baseline = 0;
  s.text_height = cv::getTextSize("0", kFont, s.scale, 1, &baseline).height;
  s.pad = std::max(6, s.text_height * 2 / 3);
  return s;
}

int textWidth(const std::string& text, const Style& s) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, s.scale, 1, &baseline).width;
}

// Text whose top-left corner is at (x, y_top).
void drawText(cv::Mat3b& canvas, const std::string& text, int x, int y_top, const Style& s,
              const cv::Scalar& colour = kInk) {
  cv::putText(canvas, text, cv::Point(x, y_top + s.text_height), kFont, s.scale, colour, 1, cv::LINE_AA);
}

int enlargement(int rows) { return rows >= kMinPictureRows ? 1 : (kMinPictureRows + rows - 1) / std::max(rows, 1); }

cv::Mat3b enlarge(const cv::Mat3b& image) {
  const int k = enlargement(image.rows);
  if (k == 1) return image;
  cv::Mat3b big;
  cv::resize(image, big, cv::Size(image.cols * k, image.rows * k), 0, 0, cv::INTER_NEAREST);
  return big;
}

// The picture: a title line above, the image on the left, the legend panel (as tall as the image) on the right.
cv::Mat3b compose(const cv::Mat3b& image, const cv::Mat3b& panel, const std::string& title, const Style& s) {
  const int title_rows = s.text_height + 2 * s.pad;
  const int width = std::max(image.cols + panel.cols, textWidth(title, s) + 2 * s.pad);
  cv::Mat3b canvas(title_rows + std::max(image.rows, panel.rows), width, cv::Vec3b(255, 255, 255));
  drawText(canvas, title, s.pad, s.pad, s);
  image.copyTo(canvas(cv::Rect(0, title_rows, image.cols, image.rows)));
  panel.copyTo(canvas(cv::Rect(image.cols, title_rows, panel.cols, panel.rows)));
  return canvas;
}

// JET from level 0 (range.low) to 255 (range.high).
const cv::Mat3b& jet() {
  static const cv::Mat3b lut = [] {
    cv::Mat1b levels(256, 1);
    for (int i = 0; i < 256; ++i) levels(i, 0) = static_cast<uchar>(i);
    cv::Mat colour;
    cv::applyColorMap(levels, colour, cv::COLORMAP_JET);
    return cv::Mat3b(colour);
  }();
  return lut;
}

cv::Vec3b colourOf(double d, DisparityRange range) {
  const double t = std::clamp((d - range.low) / (range.high - range.low), 0.0, 1.0);
  return jet()(static_cast<int>(std::lround(t * 255.0)), 0);
}

// Tick values: multiples of 1, 2 or 5 x 10^k, at most 6 of them inside the range.
std::vector<double> ticks(DisparityRange range) {
  const double span = range.high - range.low;
  double step = std::pow(10.0, std::floor(std::log10(span / 5.0)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (span / (step * m) <= 5.0) {
      step *= m;
      break;
    }
  }
  std::vector<double> out;
  for (double v = std::ceil(range.low / step - 1e-9) * step; v <= range.high + 1e-9; v += step) out.push_back(v);
  return out;
}

std::string tickLabel(double v) {
  char text[32];
  std::snprintf(text, sizeof text, std::fabs(v - std::round(v)) < 1e-9 ? "%.0f" : "%.1f", v);
  return text;
}

// The colour bar: "disparity [px]" above a vertical JET bar (high at the top) with its ticks, then a black swatch
// naming the colour of pixels without a value.
cv::Mat3b colourBar(DisparityRange range, int rows, const std::string& no_value, const Style& s) {
  const int bar_width = std::max(14, s.text_height * 2);
  const int tick = s.pad / 2 + 2;
  int label_width = 0;
  const std::vector<double> values = ticks(range);
  for (const double v : values) label_width = std::max(label_width, textWidth(tickLabel(v), s));
  const std::string header = "disparity [px]";
  const int width = std::max({s.pad + bar_width + tick + 4 + label_width, textWidth(header, s),
                              bar_width + s.pad + textWidth(no_value, s)}) +
                    2 * s.pad;
  cv::Mat3b panel(rows, width, cv::Vec3b(255, 255, 255));
  const int line = s.text_height + s.pad;
  drawText(panel, header, s.pad, s.pad, s);
  const int bar_top = s.pad + line + s.text_height / 2;
  const int bar_bottom = rows - 2 * line - s.pad;  // room below for the swatch
  const int x0 = s.pad;
  for (int y = bar_top; y <= bar_bottom; ++y) {
    const double t = bar_bottom == bar_top ? 0.0 : static_cast<double>(bar_bottom - y) / (bar_bottom - bar_top);
    const cv::Vec3b c = colourOf(range.low + t * (range.high - range.low), range);
    cv::line(panel, cv::Point(x0, y), cv::Point(x0 + bar_width - 1, y), cv::Scalar(c[0], c[1], c[2]));
  }
  cv::rectangle(panel, cv::Point(x0, bar_top), cv::Point(x0 + bar_width - 1, bar_bottom), kInk);
  for (const double v : values) {
    const double t = (v - range.low) / (range.high - range.low);
    const int y = bar_bottom - static_cast<int>(std::lround(t * (bar_bottom - bar_top)));
    cv::line(panel, cv::Point(x0 + bar_width, y), cv::Point(x0 + bar_width + tick, y), kInk);
    drawText(panel, tickLabel(v), x0 + bar_width + tick + 4, y - s.text_height / 2, s);
  }
  const int swatch_top = rows - line - s.pad;
  cv::rectangle(panel, cv::Rect(x0, swatch_top, bar_width, s.text_height + 2), cv::Scalar(0, 0, 0), cv::FILLED);
  drawText(panel, no_value, x0 + bar_width + s.pad, swatch_top + 1, s);
  return panel;
}

cv::Mat3b colourise(const cv::Mat1f& disparity, const cv::Mat1b& has_value, DisparityRange range) {
  cv::Mat3b out(disparity.size(), kNoValue);
  for (int y = 0; y < disparity.rows; ++y)
    for (int x = 0; x < disparity.cols; ++x)
      if (has_value(y, x) && std::isfinite(disparity(y, x))) out(y, x) = colourOf(disparity(y, x), range);
  return out;
}

cv::Mat3b picture(const cv::Mat3b& image, DisparityRange range, const std::string& title,
                  const std::string& no_value) {
  const cv::Mat3b big = enlarge(image);
  const Style s = styleFor(big.rows);
  return compose(big, colourBar(range, big.rows, no_value, s), title, s);
}

std::string percent(long long part, long long whole) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%", whole > 0 ? 100.0 * static_cast<double>(part) / whole : 0.0);
  return text;
}

}  // namespace

DisparityRange pictureRange(const GroundTruth* truth, int disparities) {
  DisparityRange r{0.0, static_cast<double>(std::max(disparities - 1, 1))};
  if (truth != nullptr && cv::countNonZero(truth->known) > 0) {
    double lo = 0.0, hi = 0.0;
    cv::minMaxLoc(truth->disparity, &lo, &hi, nullptr, nullptr, truth->known);
    r.low = std::floor(lo);
    r.high = std::max(std::ceil(hi), r.low + 1.0);
  }
  return r;
}

cv::Mat3b disparityPicture(const cv::Mat1f& disparity, DisparityRange range, const std::string& title,
                           const std::string& no_value) {
  const cv::Mat1b all(disparity.size(), 255);
  return picture(colourise(disparity, all, range), range, title, no_value);
}

cv::Mat3b disparityPicture(const DisparityMap& map, DisparityRange range, const std::string& title) {
  return picture(colourise(map.toFloat(), map.valid, range), range, title, "no disparity (invalid)");
}

cv::Mat3b groundTruthPicture(const GroundTruth& truth, DisparityRange range, const std::string& title) {
  return picture(colourise(truth.disparity, truth.known, range), range, title, "unknown");
}

ErrorBins errorBins(const DisparityMap& map, const GroundTruth& truth) {
  if (map.value.size() != truth.disparity.size())
    throw InputError("errorBins: the map and the ground truth differ in size");
  const cv::Mat1f estimate = map.toFloat();
  ErrorBins b;
  for (int y = 0; y < estimate.rows; ++y) {
    for (int x = 0; x < estimate.cols; ++x) {
      if (!truth.known(y, x)) {
        ++b.unknown;
        continue;
      }
      const float est = estimate(y, x);
      if (!map.valid(y, x) || !std::isfinite(est)) {
        ++b.no_output;
        continue;
      }
      // The same arithmetic as stereo::evaluate, so that the bins above 1 px add up to its bad1 count.
      const double err = std::fabs(static_cast<double>(est) - truth.disparity(y, x));
      if (err > 4.0)
        ++b.over_4;
      else if (err > 2.0)
        ++b.up_to_4;
      else if (err > 1.0)
        ++b.up_to_2;
      else
        ++b.good;
    }
  }
  return b;
}

cv::Mat3b errorPicture(const DisparityMap& map, const GroundTruth& truth, const cv::Mat1b& left,
                       const std::string& title) {
  if (map.value.size() != truth.disparity.size() || left.size() != truth.disparity.size())
    throw InputError("errorPicture: the map, the ground truth and the left image differ in size");
  const cv::Mat1f estimate = map.toFloat();
  cv::Mat3b image(left.size());
  for (int y = 0; y < left.rows; ++y) {
    for (int x = 0; x < left.cols; ++x) {
      const int g = left(y, x);
      // Known and right: the grey image, a little dimmed; unknown: darker, so the bins stand out.
      const uchar grey = static_cast<uchar>(truth.known(y, x) ? 40 + g * 170 / 255 : g * 90 / 255);
      cv::Vec3b c(grey, grey, grey);
      if (truth.known(y, x)) {
        const float est = estimate(y, x);
        if (!map.valid(y, x) || !std::isfinite(est)) {
          c = kNoOutput;
        } else {
          const double err = std::fabs(static_cast<double>(est) - truth.disparity(y, x));
          if (err > 4.0)
            c = kErrOver4;
          else if (err > 2.0)
            c = kErr4;
          else if (err > 1.0)
            c = kErr2;
        }
      }
      image(y, x) = c;
    }
  }
  const ErrorBins b = errorBins(map, truth);
  const long long evaluated = b.good + b.up_to_2 + b.up_to_4 + b.over_4;
  const long long known = evaluated + b.no_output;
  const cv::Mat3b big = enlarge(image);
  const Style s = styleFor(big.rows);
  struct Row {
    cv::Vec3b colour;
    std::string text;
  };
  const std::vector<Row> rows = {
      {cv::Vec3b(200, 200, 200), "<= 1 px  " + percent(b.good, evaluated)},
      {kErr2, "1-2 px  " + percent(b.up_to_2, evaluated)},
      {kErr4, "2-4 px  " + percent(b.up_to_4, evaluated)},
      {kErrOver4, "> 4 px  " + percent(b.over_4, evaluated)},
      {kNoOutput, "no output  " + percent(b.no_output, known) + " of GT"},
      {cv::Vec3b(60, 60, 60), "no ground truth"},
  };
  const std::vector<std::string> header = {"error vs truth", "(% of valid pixels)"};
  const int swatch = std::max(14, s.text_height * 2);
  int width = 0;
  for (const std::string& h : header) width = std::max(width, textWidth(h, s));
  for (const Row& r : rows) width = std::max(width, swatch + s.pad + textWidth(r.text, s));
  const int line = s.text_height + s.pad;
  const int needed = s.pad + static_cast<int>(header.size()) * line + s.pad +
                     static_cast<int>(rows.size()) * (line + s.pad / 2);
  // A short picture: the panel grows below the image rather than overlapping itself.
  cv::Mat3b panel(std::max(big.rows, needed), width + 2 * s.pad, cv::Vec3b(255, 255, 255));
  int y = s.pad;
  for (const std::string& h : header) {
    drawText(panel, h, s.pad, y, s);
    y += line;
  }
  y += s.pad;
  for (const Row& r : rows) {
    const cv::Rect box(s.pad, y - 1, swatch, s.text_height + 2);
    cv::rectangle(panel, box, cv::Scalar(r.colour[0], r.colour[1], r.colour[2]), cv::FILLED);
    cv::rectangle(panel, box, kInk);
    drawText(panel, r.text, s.pad + swatch + s.pad, y, s);
    y += line + s.pad / 2;
  }
  return compose(big, panel, title, s);
}

void writePicture(const std::string& path, const cv::Mat3b& picture) {
  bool written = false;
  try {
    written = cv::imwrite(path, picture);
  } catch (const cv::Exception& e) {
    throw InputError("'" + path + "': cannot write image (" + e.err + ")");
  }
  if (!written) throw InputError("'" + path + "': cannot write image");
}

std::vector<PictureFile> writeRunPictures(OutputStage& stage, const RunPictures& p) {
  if (p.map == nullptr || p.left == nullptr) throw std::invalid_argument("writeRunPictures: map and left are needed");
  const DisparityRange range = pictureRange(p.truth, p.disparities);
  std::vector<PictureFile> files;
  const auto add = [&](const std::string& file, const std::string& caption, const cv::Mat3b& picture) {
    writePicture(stage.stage(file), picture);
    files.push_back({file, caption});
  };
  add("disparity.png", p.map_title, disparityPicture(*p.map, range, p.map_title));
  if (p.truth != nullptr) {
    add("gt.png", "ground truth", groundTruthPicture(*p.truth, range, "ground truth"));
    add("error.png", p.map_title + ": error against the ground truth",
        errorPicture(*p.map, *p.truth, *p.left, p.map_title + " vs ground truth"));
  }
  if (p.stereobm != nullptr) add("stereobm.png", p.stereobm_title, disparityPicture(*p.stereobm, range, p.stereobm_title));
  if (p.stereosgbm != nullptr)
    add("stereosgbm.png", p.stereosgbm_title, disparityPicture(*p.stereosgbm, range, p.stereosgbm_title));
  return files;
}

}  // namespace stereo
