// --scene DIR and --frame-id ID, the same in stereo_tb and stereo_golden: the folder is read by stereo::openScene
// (every Middlebury layout, make_scene's, KITTI 2012/2015), so a scene runs with --scene alone.
#pragma once

#include <optional>
#include <string>

#include "stereo/scenes.hpp"
#include "stereo/warnings.hpp"

namespace CLI {
class App;
}

namespace stereo {

struct SceneOptions {
  std::string dir;       // --scene
  std::string frame_id;  // --frame-id (KITTI)
};

// Adds --scene and --frame-id to the Input group.
void addSceneOptions(CLI::App& app, SceneOptions& options);

// The scene the command line names, nullopt without --scene. gt_scale: --gt-scale when given (overrides the
// layout's). Warns ("no_effect") when --frame-id is given for a folder that is not KITTI or without --scene.
std::optional<Scene> openGivenScene(const SceneOptions& options, std::optional<double> gt_scale, Warnings& warnings);

}  // namespace stereo
