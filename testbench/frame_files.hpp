// The files a stereo_tb input option names: one image, a printf pattern of numbered frames, or a folder of frames.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace tb {

// True when `spec` names a sequence: an existing folder, or a path with one printf integer conversion (%d, %i, %u,
// optionally with a zero flag and a width, e.g. left_%04d.png).
bool isFrameSequence(const std::string& spec);

// The frames `spec` names, in order, at most `limit` of them (0 = all):
// - a folder: its regular files with an image extension (png, pgm, ppm, pbm, pfm, jpg, jpeg, bmp, tif, tiff; any
//   case), sorted by name;
// - a pattern: the numbered files from 0 (or from 1 when frame 0 does not exist) up to the first number missing;
// - anything else: that one file.
// Throws stereo::InputError for a pattern with more than one conversion or a sequence without a frame.
std::vector<std::string> frameFiles(const std::string& spec, std::size_t limit = 0);

}  // namespace tb
