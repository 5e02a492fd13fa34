// Synthetic Middlebury-style stereo scenes with exact ground truth: a background plane and a few textured
// foreground rectangles and discs at several depths, rendered into a rectified left/right pair. The scene
// model is described in data/README.md. Everything is a deterministic function of Params (same seed, same
// pixels on every platform with IEEE double arithmetic: the generator uses no library maths beyond floor).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace scenegen {

struct Params {
  int width = 320;
  int height = 240;
  std::uint32_t seed = 1;
  int max_disparity = 40;          // disparity of the nearest fronto-parallel layer; no pixel exceeds it
  int layers = 4;                  // foreground surfaces in front of the background
  int slanted = 1;                 // how many of them are slanted planes (the farthest ones)
  bool integer_disparities = false;// every surface, background included, fronto-parallel at an integer disparity
};

// Throws stereo::InputError (one line naming the parameter) when a field is out of range.
void validate(const Params& params);

// Disparity plane in left-image coordinates: d(x, y) = a + b x + c y. Fronto-parallel when b = c = 0.
struct Plane {
  double a = 0.0, b = 0.0, c = 0.0;
  double at(double x, double y) const { return a + b * x + c * y; }
  bool frontoParallel() const { return b == 0.0 && c == 0.0; }
};

// Texture features in left-image coordinates of the surface point.
struct Blob {
  double cx, cy, radius, delta;  // adds delta inside the disc
};
struct Edge {
  double px, py, nx, ny, delta;  // adds delta where (x - px, y - py) . (nx, ny) > 0
};
struct Texture {
  std::uint64_t seed = 0;  // value-noise lattice hash seed
  double mean = 128.0;     // grey level the noise varies around
  double contrast = 80.0;  // noise amplitude in grey levels
  std::vector<Blob> blobs;
  std::vector<Edge> edges;
};

enum class Shape { kEverywhere, kRectangle, kDisc };

struct Surface {
  Shape shape = Shape::kEverywhere;
  // Rectangle: [x0, x1) x [y0, y1). Disc: centre (x0, y0), radius x1 (y1 unused). Left-image coordinates.
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  Plane plane;
  Texture texture;

  bool contains(double x, double y) const;
  double disparityAt(double x, double y) const { return plane.at(x, y); }
  // Grey level of the surface point at left-image coordinates (x, y), before rounding to 8 bits.
  double intensityAt(double x, double y) const;
};

struct Scene {
  cv::Mat1b left, right;          // 8-bit grey im0 / im1
  cv::Mat1f gt_left, gt_right;    // exact disparities; left (x, y) matches right (x - d, y)
  cv::Mat1b nonocc;               // Middlebury 2014 mask0nocc: 255 non-occluded, 128 occluded, 0 no ground truth
  cv::Mat1b labels_left, labels_right;  // index into surfaces of the visible surface (0 = background)
  std::vector<Surface> surfaces;  // [0] the background, then the layers, farthest first (levels rise with index)
  Params params;
};

// Builds the scene for params (validated first).
Scene generate(const Params& params);

// Middlebury 2014 calib.txt text: nominal cameras, width, height, ndisp (the next multiple of 16 above the
// largest disparity), isint, vmin, vmax.
std::string calibText(const Scene& scene);

// Writes im0.png, im1.png, disp0GT.pfm, disp1GT.pfm, mask0nocc.png and calib.txt into dir, all together or
// none (stereo::OutputStage). Throws stereo::InputError when dir cannot be created or written.
void writeScene(const Scene& scene, const std::string& dir);

}  // namespace scenegen
