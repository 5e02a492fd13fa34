// Fuzz target: stereo::readPfm on arbitrary bytes, and loadGroundTruth on the same file (its PFM path).
// Contract: InputError or an image that the file really holds: a header, then exactly 4 bytes per pixel; the image
// writes back and reads again bit for bit; as ground truth, a pixel is known exactly when its value is finite.
#include <cmath>
#include <cstdint>
#include <cstring>

#include <opencv2/core.hpp>

#include "fuzz_target.hpp"
#include "stereo/errors.hpp"
#include "stereo/ground_truth.hpp"
#include "stereo/pfm.hpp"

namespace stereo_fuzz {

namespace {

// "Pf" + separator, then the three shortest tokens and their separators: "Pf\n1 1\n1\n".
constexpr std::size_t kShortestHeader = 9;

void checkRoundTrip(const cv::Mat1f& image) {
  const ScratchFile copy("roundtrip.pfm");
  stereo::writePfm(copy.path(), image);
  const cv::Mat1f back = stereo::readPfm(copy.path());
  require(back.size() == image.size(), "write then read changed the size");
  for (int y = 0; y < image.rows; ++y) {
    require(std::memcmp(back[y], image[y], sizeof(float) * static_cast<std::size_t>(image.cols)) == 0,
            "write then read changed a pixel's bits");
  }
}

void checkGroundTruth(const std::string& path, const cv::Mat1f& image) {
  const stereo::GroundTruth gt = stereo::loadGroundTruth(path, 1.0);
  require(gt.disparity.size() == image.size() && gt.known.size() == image.size(),
          "ground truth differs in size from the PFM");
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const bool finite = std::isfinite(image(y, x));
      require((gt.known(y, x) != 0) == finite, "a pixel is known exactly when its value is finite");
      require(finite ? gt.disparity(y, x) == image(y, x) : gt.disparity(y, x) == 0.0f,
              "ground truth at scale 1 equals the PFM value where known, 0 elsewhere");
    }
  }
}

}  // namespace

Outcome fuzzOne(const std::uint8_t* data, std::size_t size) {
  const ScratchFile input("input.pfm");
  input.write(data, size);
  cv::Mat1f image;
  try {
    image = stereo::readPfm(input.path());
  } catch (const stereo::InputError&) {
    return Outcome::kRejected;
  }
  require(!image.empty() && image.isContinuous(), "an accepted PFM is a non-empty continuous image");
  const std::size_t data_bytes = image.total() * sizeof(float);
  require(size >= kShortestHeader + data_bytes, "the image holds more pixels than the file has bytes for");
  require(data[0] == 'P' && data[1] == 'f', "accepted a file without the 'Pf' magic");
  checkRoundTrip(image);
  checkGroundTruth(input.path(), image);
  return Outcome::kAccepted;
}

}  // namespace stereo_fuzz
