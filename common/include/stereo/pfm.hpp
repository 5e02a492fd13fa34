// Portable Float Map, read and written by us: OpenCV 4.6's reader multiplies the data by the magnitude of the
// header's scale field, which Middlebury writes as -1/255 (see ../shared/middlebury/README.md). Here the scale
// field gives only the byte order (negative = little-endian); rows are stored bottom to top.
#pragma once

#include <string>

#include <opencv2/core.hpp>

namespace stereo {

// Reads a single-channel "Pf" file; throws InputError (one line) when missing, truncated or malformed.
cv::Mat1f readPfm(const std::string& path);
// Writes a single-channel little-endian PFM (scale field -1), rows bottom to top; throws InputError on failure.
void writePfm(const std::string& path, const cv::Mat1f& image);

}  // namespace stereo
