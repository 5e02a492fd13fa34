#include "frame_files.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <regex>

#include "stereo/errors.hpp"

namespace tb {

namespace {

namespace fs = std::filesystem;

const std::regex& conversion() {
  static const std::regex re("%0?[0-9]*[diu]");
  return re;
}

bool isImageFile(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* known : {".png", ".pgm", ".ppm", ".pbm", ".pfm", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff"})
    if (ext == known) return true;
  return false;
}

std::string numbered(const std::string& pattern, std::size_t i) {
  std::vector<char> buffer(pattern.size() + 32);
  std::snprintf(buffer.data(), buffer.size(), pattern.c_str(), static_cast<int>(i));
  return buffer.data();
}

}  // namespace

bool isFrameSequence(const std::string& spec) {
  std::error_code ec;
  return fs::is_directory(spec, ec) || std::regex_search(spec, conversion());
}

std::vector<std::string> frameFiles(const std::string& spec, std::size_t limit) {
  std::vector<std::string> files;
  std::error_code ec;
  if (fs::is_directory(spec, ec)) {
    for (const fs::directory_entry& e : fs::directory_iterator(spec))
      if (e.is_regular_file() && isImageFile(e.path())) files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    if (files.empty()) throw stereo::InputError("folder '" + spec + "' holds no image files");
  } else if (std::regex_search(spec, conversion())) {
    const auto conversions = std::distance(std::sregex_iterator(spec.begin(), spec.end(), conversion()),
                                           std::sregex_iterator());
    if (conversions != 1 || std::count(spec.begin(), spec.end(), '%') != 1)
      throw stereo::InputError("pattern '" + spec + "' must hold exactly one %d-style conversion and no other '%'");
    std::size_t i = fs::exists(numbered(spec, 0)) ? 0 : 1;
    for (; fs::exists(numbered(spec, i)) && (limit == 0 || files.size() < limit); ++i)
      files.push_back(numbered(spec, i));
    if (files.empty()) throw stereo::InputError("no file matches '" + spec + "' (frame 0 or 1 must exist)");
  } else {
    files.push_back(spec);
  }
  if (limit > 0 && files.size() > limit) files.resize(limit);
  return files;
}

}  // namespace tb
