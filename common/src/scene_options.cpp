#include "stereo/scene_options.hpp"

#include <CLI/CLI.hpp>

#include "stereo/cli.hpp"

namespace stereo {

void addSceneOptions(CLI::App& app, SceneOptions& o) {
  app.add_option("--scene", o.dir,
                 "scene folder: Middlebury 2001/2003/2005/2006/2014, make_scene's, or KITTI 2012/2015 (the folder "
                 "holding image_0/image_1 or image_2/image_3); sets the images, ground truth, mask and disparities")
      ->group(cli::kInput);
  app.add_option("--frame-id", o.frame_id, "KITTI frame, e.g. 000000_10 (default: the first with ground truth)")
      ->group(cli::kInput);
}

std::optional<Scene> openGivenScene(const SceneOptions& o, std::optional<double> gt_scale, Warnings& warnings) {
  if (o.dir.empty()) {
    if (!o.frame_id.empty()) warnings.add("no_effect", "--frame-id has no effect without --scene");
    return std::nullopt;
  }
  SceneRequest request;
  request.gt_scale = gt_scale;
  request.frame_id = o.frame_id;
  Scene scene = openScene(o.dir, request);
  if (!o.frame_id.empty() && scene.layout != "kitti")
    warnings.add("no_effect", "--frame-id has no effect: '" + o.dir + "' is a " + scene.set +
                                  " Middlebury folder (one pair), not KITTI");
  return scene;
}

}  // namespace stereo
