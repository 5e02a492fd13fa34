// Fuzz target: stereo::readSceneIndex (the Middlebury scenes.tsv parser) on arbitrary text.
// Contract: InputError, or a non-empty list of uniquely named scenes whose numbers are in range and whose file
// paths all lie in the scene's own folder next to the index.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "fuzz_target.hpp"
#include "stereo/errors.hpp"
#include "stereo/scenes.hpp"

namespace stereo_fuzz {

namespace {

// Textually below folder, with no ".." stepping back out of it.
bool inFolder(const std::string& path, const std::string& folder) {
  if (path.empty()) return true;
  if (path.size() <= folder.size() || path.compare(0, folder.size(), folder) != 0) return false;
  const std::filesystem::path rest(path.substr(folder.size()));
  return std::find(rest.begin(), rest.end(), "..") == rest.end();
}

void checkScene(const stereo::Scene& s, const std::string& index_folder) {
  require(!s.name.empty() && s.name != "." && s.name != ".." && s.name.find('/') == std::string::npos,
          "a scene name is a plain folder name");
  require(s.gt_scale > 0.0 && std::isfinite(s.gt_scale), "gt_scale is positive and finite");
  require(s.max_disp_px >= 0.0 && std::isfinite(s.max_disp_px), "max_disp_px is >= 0 and finite");
  require(s.num_disparities >= 0 && s.num_disparities % 16 == 0, "num_disparities is a multiple of 16");
  require(!s.left.empty() && !s.right.empty(), "a scene has both images");
  const std::string folder = index_folder + "/" + s.name + "/";
  for (const std::string* p : {&s.left, &s.right, &s.gt, &s.gt_right, &s.nonocc_mask, &s.all_mask, &s.disc_mask})
    require(inFolder(*p, folder), "every path lies in the scene's folder");
  require(s.mask_kind.empty() || s.mask_kind == "2003" || s.mask_kind == "2014", "mask_kind is a known kind");
}

}  // namespace

Outcome fuzzOne(const std::uint8_t* data, std::size_t size) {
  const ScratchFile input("scenes.tsv");
  input.write(data, size);
  std::vector<stereo::Scene> scenes;
  try {
    scenes = stereo::readSceneIndex(input.path());
  } catch (const stereo::InputError&) {
    return Outcome::kRejected;
  }
  require(!scenes.empty(), "an accepted index lists a scene");
  std::set<std::string> names;
  for (const stereo::Scene& s : scenes) {
    checkScene(s, ScratchFile::folder().string());
    require(names.insert(s.name).second, "scene names are unique");
  }
  return Outcome::kAccepted;
}

}  // namespace stereo_fuzz
