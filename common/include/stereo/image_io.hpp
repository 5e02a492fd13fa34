// Loading and writing images and maps.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "stereo/disparity_map.hpp"

namespace stereo {

// cv::imread(path, imread_flags); throws InputError when the file is missing, unreadable or empty.
cv::Mat loadImage(const std::string& path, int imread_flags);
// cv::imread(path, cv::IMREAD_GRAYSCALE); throws InputError when the file is missing, unreadable or empty.
cv::Mat1b loadGray(const std::string& path);

// Middlebury PFM of the map's float disparities (+inf where invalid, scale field -1).
void writeDisparityPfm(const std::string& path, const DisparityMap& map);
// Colour-mapped PNG: disparity / max_disparity through a colour map, invalid pixels black.
void writeDisparityPng(const std::string& path, const DisparityMap& map, int max_disparity);

}  // namespace stereo
