// Image loading with one-line InputErrors, and the two disparity writers (PFM for numbers, PNG for eyes).
#include "stereo/image_io.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "stereo/errors.hpp"
#include "stereo/pfm.hpp"

namespace stereo {

namespace fs = std::filesystem;

namespace {

// OpenCV 4.6's imread catches a decoder's exception itself, prints it on std::cerr and returns an empty Mat (a
// truncated PGM does this). While an image loads, std::cerr goes to a string instead, so that the reason ends up
// in our one-line InputError rather than as extra lines on the tool's stderr.
class CerrCapture {
 public:
  CerrCapture() : saved_(std::cerr.rdbuf(captured_.rdbuf())) {}
  ~CerrCapture() { std::cerr.rdbuf(saved_); }
  CerrCapture(const CerrCapture&) = delete;
  CerrCapture& operator=(const CerrCapture&) = delete;

  // The reason in OpenCV's "... error: (-2:Unspecified error) <reason> in function '...'" text; "" when none.
  std::string reason() const {
    const std::string text = captured_.str();
    const std::size_t code = text.find("error: (");
    const std::size_t start = code == std::string::npos ? code : text.find(") ", code);
    if (start == std::string::npos) return "";
    const std::size_t end = std::min(text.find(" in function", start), text.find('\n', start));
    return text.substr(start + 2, end == std::string::npos ? std::string::npos : end - start - 2);
  }

 private:
  std::ostringstream captured_;
  std::streambuf* saved_;
};

}  // namespace

cv::Mat loadImage(const std::string& path, int imread_flags) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError("'" + path + "': file not found");
  if (fs::is_directory(path, ec)) throw InputError("'" + path + "': is a folder, expected an image file");
  cv::Mat image;
  std::string decoder_reason;
  try {
    const CerrCapture capture;
    image = cv::imread(path, imread_flags);
    decoder_reason = capture.reason();
  } catch (const cv::Exception& e) {
    // Some decoders throw on corrupt data instead of returning an empty Mat.
    throw InputError("'" + path + "': cannot decode image (" + e.err + ")");
  }
  if (image.empty() && !decoder_reason.empty())
    throw InputError("'" + path + "': cannot decode image (" + decoder_reason + ")");
  if (image.empty()) throw InputError("'" + path + "': cannot decode image, or the image is empty");
  return image;
}

cv::Mat1b loadGray(const std::string& path) { return loadImage(path, cv::IMREAD_GRAYSCALE); }

void writeDisparityPfm(const std::string& path, const DisparityMap& map) { writePfm(path, map.toFloat()); }

void writeDisparityPng(const std::string& path, const DisparityMap& map, int max_disparity) {
  if (max_disparity <= 0) throw std::invalid_argument("writeDisparityPng: max_disparity must be > 0");
  const cv::Mat1f disparity = map.toFloat();
  cv::Mat1b level(disparity.size(), static_cast<unsigned char>(0));
  for (int y = 0; y < disparity.rows; ++y) {
    for (int x = 0; x < disparity.cols; ++x) {
      const float d = disparity(y, x);
      if (!std::isfinite(d)) continue;
      const float scaled = std::clamp(d / static_cast<float>(max_disparity), 0.0f, 1.0f) * 255.0f;
      level(y, x) = static_cast<unsigned char>(std::lround(scaled));
    }
  }
  cv::Mat colour;
  cv::applyColorMap(level, colour, cv::COLORMAP_JET);
  // JET starts at dark blue, so black is free to mean "no disparity".
  colour.setTo(cv::Scalar::all(0), map.valid == 0);
  bool written = false;
  try {
    written = cv::imwrite(path, colour);
  } catch (const cv::Exception& e) {
    throw InputError("'" + path + "': cannot write image (" + e.err + ")");
  }
  if (!written) throw InputError("'" + path + "': cannot write image");
}

}  // namespace stereo
