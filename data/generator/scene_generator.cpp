// Synthetic scene generator: places the surfaces from the seed, renders both views by ray-casting each pixel
// against every surface, and derives exact ground truth and occlusion from the plane equations.
#include "generator/scene_generator.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <optional>
#include <random>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "stereo/cli.hpp"
#include "stereo/config.hpp"
#include "stereo/errors.hpp"
#include "stereo/pfm.hpp"

namespace scenegen {

namespace {

constexpr int kMinSize = 8;
constexpr int kMaxLayers = 16;  // labels are 8-bit and the layer spacing must stay above a pixel or so

// Uniform numbers from std::mt19937, whose output sequence the standard fixes; the mapping to ranges is ours
// because the standard distributions may differ between standard libraries.
class Random {
 public:
  explicit Random(std::uint32_t seed) : engine_(seed) {}
  double unit() { return engine_() * (1.0 / 4294967296.0); }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  int integer(int lo, int hi) {  // [lo, hi]
    const int span = hi - lo + 1;
    return lo + std::min(span - 1, static_cast<int>(std::floor(unit() * span)));
  }
  double sign() { return (engine_() & 1u) ? 1.0 : -1.0; }
  bool coin() { return (engine_() & 1u) != 0; }
  std::uint64_t bits64() { return (static_cast<std::uint64_t>(engine_()) << 32) | engine_(); }

 private:
  std::mt19937 engine_;
};

// SplitMix64 finaliser: a well-mixed 64-bit hash built from integer operations only.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Pseudo-random value in [0, 1) at a lattice point of one noise octave.
double latticeValue(std::uint64_t seed, int octave, std::int64_t ix, std::int64_t iy) {
  const std::uint64_t h = mix(seed ^ mix(static_cast<std::uint64_t>(octave) ^
                                         mix(static_cast<std::uint64_t>(ix) ^ mix(static_cast<std::uint64_t>(iy)))));
  return (h >> 11) * (1.0 / 9007199254740992.0);
}

// Bilinear value noise with lattice spacing `cell` pixels: continuous, so a slanted surface sampled at
// non-integer positions in the right view gives the grey level the surface really has there.
double valueNoise(std::uint64_t seed, int octave, double cell, double x, double y) {
  const double u = x / cell, v = y / cell;
  const double fu = std::floor(u), fv = std::floor(v);
  const double tu = u - fu, tv = v - fv;
  const auto iu = static_cast<std::int64_t>(fu), iv = static_cast<std::int64_t>(fv);
  const double v00 = latticeValue(seed, octave, iu, iv), v10 = latticeValue(seed, octave, iu + 1, iv);
  const double v01 = latticeValue(seed, octave, iu, iv + 1), v11 = latticeValue(seed, octave, iu + 1, iv + 1);
  const double top = v00 + (v10 - v00) * tu, bottom = v01 + (v11 - v01) * tu;
  return top + (bottom - top) * tv;
}

// Octaves from 2 px (fine detail, which is what makes SAD windows unambiguous) to 16 px (shading).
struct Octave {
  double cell, weight;
};
constexpr Octave kOctaves[] = {{2.0, 0.35}, {4.0, 0.30}, {8.0, 0.20}, {16.0, 0.15}};

std::uint8_t toGrey(double value) {
  return static_cast<std::uint8_t>(std::floor(std::clamp(value, 0.0, 255.0) + 0.5));
}

// The winner among surfaces seen along one ray: the nearest (largest disparity), ties to the higher index,
// so the left view, the right view and the occlusion test all agree on who is in front.
bool nearer(double d_candidate, int candidate, double d_current, int current) {
  return d_candidate > d_current || (d_candidate == d_current && candidate > current);
}

// Where surface s is hit by the right-view ray through column xr of row y: the left-image x with
// x - d_s(x, y) = xr, when that point lies inside the surface.
struct Hit {
  double x, d;
};
std::optional<Hit> rightViewHit(const Surface& s, double xr, double y) {
  const Plane& p = s.plane;
  const double x = (xr + p.a + p.c * y) / (1.0 - p.b);
  if (!s.contains(x, y)) return std::nullopt;
  return Hit{x, p.at(x, y)};
}

Texture makeTexture(Random& rng, double x0, double y0, double x1, double y1) {
  Texture t;
  t.seed = rng.bits64();
  t.mean = rng.uniform(80.0, 175.0);
  t.contrast = rng.uniform(120.0, 150.0);  // the octave sum spreads about +-0.3: some +-40 grey levels
  const double extent = std::min(x1 - x0, y1 - y0);
  const int blobs = rng.integer(2, 5);
  for (int i = 0; i < blobs; ++i) {
    Blob b;
    b.cx = rng.uniform(x0, x1);
    b.cy = rng.uniform(y0, y1);
    b.radius = extent * rng.uniform(0.05, 0.2);
    b.delta = rng.sign() * rng.uniform(30.0, 60.0);
    t.blobs.push_back(b);
  }
  const int edges = rng.integer(1, 3);
  for (int i = 0; i < edges; ++i) {
    Edge e;
    e.px = rng.uniform(x0, x1);
    e.py = rng.uniform(y0, y1);
    e.nx = rng.uniform(-1.0, 1.0);
    e.ny = rng.uniform(-1.0, 1.0);
    e.delta = rng.sign() * rng.uniform(20.0, 45.0);
    t.edges.push_back(e);
  }
  return t;
}

double roundHalfUp(double v) { return std::floor(v + 0.5); }

Surface makeBackground(Random& rng, const Params& p) {
  Surface s;
  s.shape = Shape::kEverywhere;
  const double w = p.width, h = p.height, maxd = p.max_disparity;
  if (p.integer_disparities) {
    s.plane.a = roundHalfUp(0.2 * maxd);
  } else {
    // A receding floor-like plane: nearer towards the bottom rows, a slight tilt across the columns.
    const double centre = maxd * rng.uniform(0.15, 0.25);
    const double gx = maxd * rng.uniform(-0.05, 0.05) / w;
    const double gy = maxd * rng.uniform(0.08, 0.15) / h;
    s.plane = Plane{centre - gx * w / 2 - gy * h / 2, gx, gy};
  }
  s.texture = makeTexture(rng, 0.0, 0.0, w, h);
  return s;
}

// Foreground layer i of n: disparity levels spread over [0.4, 1] x max_disparity, the last at exactly
// max_disparity; the first `slanted` layers tilted by at most a fraction of the level spacing.
Surface makeLayer(Random& rng, const Params& p, int i) {
  Surface s;
  const double w = p.width, h = p.height, maxd = p.max_disparity;
  const int n = p.layers;
  const double spacing = 0.6 * maxd / n;
  double level = maxd * (0.4 + 0.6 * (i + 1) / n);
  if (i == n - 1)
    level = maxd;
  else
    level += spacing * rng.uniform(-0.3, 0.3);

  const double cx = w * rng.uniform(0.1, 0.9), cy = h * rng.uniform(0.1, 0.9);
  double half_w = 0, half_h = 0;
  if (rng.coin()) {
    s.shape = Shape::kRectangle;
    half_w = 0.5 * w * rng.uniform(0.15, 0.35);
    half_h = 0.5 * h * rng.uniform(0.2, 0.45);
    s.x0 = cx - half_w;
    s.x1 = cx + half_w;
    s.y0 = cy - half_h;
    s.y1 = cy + half_h;
  } else {
    s.shape = Shape::kDisc;
    const double radius = std::min(std::sqrt(w * h) * rng.uniform(0.08, 0.16), 0.45 * std::min(w, h));
    half_w = half_h = radius;
    s.x0 = cx;
    s.y0 = cy;
    s.x1 = radius;
  }

  const bool slanted = !p.integer_disparities && i < p.slanted;
  if (!slanted) {
    s.plane.a = roundHalfUp(level);
  } else {
    // The tilt direction is drawn as a vector and normalised by its L1 length (no trigonometry, so no
    // platform-dependent libm results); the disparity then varies by at most `variation` over the region.
    const double variation = spacing * rng.uniform(0.25, 0.5);
    double ux = rng.uniform(-1.0, 1.0), uy = rng.uniform(-1.0, 1.0);
    const double l1 = std::abs(ux) + std::abs(uy);
    if (l1 == 0.0) ux = 1.0;
    const double norm = l1 == 0.0 ? 1.0 : l1;
    // |b| <= 0.25 keeps the right-view solve x = (xr + a + c y) / (1 - b) well conditioned.
    const double gx = std::clamp(variation * ux / norm / half_w, -0.25, 0.25);
    const double gy = variation * uy / norm / half_h;
    const double reach = std::abs(gx) * half_w + std::abs(gy) * half_h;
    const double centre = std::min(level, maxd - reach);
    s.plane = Plane{centre - gx * cx - gy * cy, gx, gy};
  }
  s.texture = makeTexture(rng, cx - half_w, cy - half_h, cx + half_w, cy + half_h);
  return s;
}

std::string formatNumber(double v, int decimals) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(decimals) << v;
  return out.str();
}

}  // namespace

bool Surface::contains(double x, double y) const {
  switch (shape) {
    case Shape::kEverywhere:
      return true;
    case Shape::kRectangle:
      return x >= x0 && x < x1 && y >= y0 && y < y1;
    case Shape::kDisc: {
      const double dx = x - x0, dy = y - y0;
      return dx * dx + dy * dy <= x1 * x1;
    }
  }
  return false;
}

double Surface::intensityAt(double x, double y) const {
  double noise = 0.0;
  for (int o = 0; o < static_cast<int>(std::size(kOctaves)); ++o)
    noise += kOctaves[o].weight * (2.0 * valueNoise(texture.seed, o, kOctaves[o].cell, x, y) - 1.0);
  double value = texture.mean + texture.contrast * noise;
  for (const Blob& b : texture.blobs) {
    const double dx = x - b.cx, dy = y - b.cy;
    if (dx * dx + dy * dy <= b.radius * b.radius) value += b.delta;
  }
  for (const Edge& e : texture.edges)
    if ((x - e.px) * e.nx + (y - e.py) * e.ny > 0.0) value += e.delta;
  return value;
}

void validate(const Params& p) {
  const auto check = [](bool ok, const std::string& what) {
    if (!ok) throw stereo::InputError(what);
  };
  check(p.width >= kMinSize && p.width <= stereo::Limits::kMaxLineWidth,
        "scene width " + std::to_string(p.width) + " is outside " + std::to_string(kMinSize) + ".." +
            std::to_string(stereo::Limits::kMaxLineWidth));
  check(p.height >= kMinSize && p.height <= stereo::Limits::kMaxHeight,
        "scene height " + std::to_string(p.height) + " is outside " + std::to_string(kMinSize) + ".." +
            std::to_string(stereo::Limits::kMaxHeight));
  check(p.max_disparity >= 1 && p.max_disparity < p.width,
        "max disparity " + std::to_string(p.max_disparity) + " is outside 1..width-1 (" +
            std::to_string(p.width - 1) + ")");
  check(p.layers >= 0 && p.layers <= kMaxLayers,
        "layer count " + std::to_string(p.layers) + " is outside 0.." + std::to_string(kMaxLayers));
  check(p.slanted >= 0 && p.slanted <= p.layers,
        "slanted layer count " + std::to_string(p.slanted) + " is outside 0..layers (" + std::to_string(p.layers) +
            ")");
}

Scene generate(const Params& params) {
  validate(params);
  Scene scene;
  scene.params = params;
  Random rng(params.seed);
  scene.surfaces.push_back(makeBackground(rng, params));
  for (int i = 0; i < params.layers; ++i) scene.surfaces.push_back(makeLayer(rng, params, i));

  const int w = params.width, h = params.height;
  const int count = static_cast<int>(scene.surfaces.size());
  scene.left.create(h, w);
  scene.right.create(h, w);
  scene.gt_left.create(h, w);
  scene.gt_right.create(h, w);
  scene.nonocc.create(h, w);
  scene.labels_left.create(h, w);
  scene.labels_right.create(h, w);

  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      // Left view: the ray through (x, y) meets each surface at (x, y) itself.
      int best = 0;
      double d = scene.surfaces[0].disparityAt(x, y);
      for (int s = 1; s < count; ++s) {
        const Surface& surface = scene.surfaces[s];
        if (!surface.contains(x, y)) continue;
        const double ds = surface.disparityAt(x, y);
        if (nearer(ds, s, d, best)) {
          best = s;
          d = ds;
        }
      }
      scene.left(y, x) = toGrey(scene.surfaces[best].intensityAt(x, y));
      scene.gt_left(y, x) = static_cast<float>(d);
      scene.labels_left(y, x) = static_cast<std::uint8_t>(best);

      // Occluded when the point's right-view position is off the image or some other surface is nearer there.
      const double xr = x - d;
      bool visible = xr >= 0.0 && xr <= w - 1.0;
      for (int t = 0; visible && t < count; ++t) {
        if (t == best) continue;
        const std::optional<Hit> hit = rightViewHit(scene.surfaces[t], xr, y);
        if (hit && nearer(hit->d, t, d, best)) visible = false;
      }
      scene.nonocc(y, x) = visible ? 255 : 128;

      // Right view: the ray through (x, y) meets surface s where x_s - d_s(x_s, y) = x.
      int best_r = -1;
      Hit hit_r{0.0, 0.0};
      for (int s = 0; s < count; ++s) {
        const std::optional<Hit> hit = rightViewHit(scene.surfaces[s], x, y);
        if (hit && (best_r < 0 || nearer(hit->d, s, hit_r.d, best_r))) {
          best_r = s;
          hit_r = *hit;
        }
      }
      scene.right(y, x) = toGrey(scene.surfaces[best_r].intensityAt(hit_r.x, y));
      scene.gt_right(y, x) = static_cast<float>(hit_r.d);
      scene.labels_right(y, x) = static_cast<std::uint8_t>(best_r);
    }
  }
  return scene;
}

std::string calibText(const Scene& scene) {
  double lo = 0, hi = 0;
  cv::minMaxLoc(scene.gt_left, &lo, &hi);
  double lo_r = 0, hi_r = 0;
  cv::minMaxLoc(scene.gt_right, &lo_r, &hi_r);
  const double largest = std::max(hi, hi_r);
  const int ndisp = (static_cast<int>(std::floor(largest)) / 16 + 1) * 16;
  const int w = scene.params.width, h = scene.params.height;
  // The scene comes from no camera: focal length (= width), principal point and baseline are nominal values
  // so that calib.txt parsers find every key they expect.
  const std::string f = formatNumber(w, 3), cx = formatNumber((w - 1) / 2.0, 3), cy = formatNumber((h - 1) / 2.0, 3);
  const std::string camera = "[" + f + " 0 " + cx + "; 0 " + f + " " + cy + "; 0 0 1]";
  std::ostringstream out;
  out << "cam0=" << camera << '\n'
      << "cam1=" << camera << '\n'
      << "doffs=0\n"
      << "baseline=100\n"
      << "width=" << w << '\n'
      << "height=" << h << '\n'
      << "ndisp=" << ndisp << '\n'
      << "isint=" << (scene.params.integer_disparities ? 1 : 0) << '\n'
      << "vmin=" << static_cast<int>(std::floor(lo)) << '\n'
      << "vmax=" << static_cast<int>(std::ceil(hi)) << '\n'
      << "dyavg=0\n"
      << "dymax=0\n";
  return out.str();
}

void writeScene(const Scene& scene, const std::string& dir) {
  stereo::OutputStage stage(dir);
  const auto writePng = [&stage](const std::string& name, const cv::Mat& image) {
    if (!cv::imwrite(stage.stage(name), image))
      throw stereo::InputError("cannot write '" + stage.dir() + "/" + name + "'");
  };
  writePng("im0.png", scene.left);
  writePng("im1.png", scene.right);
  writePng("mask0nocc.png", scene.nonocc);
  stereo::writePfm(stage.stage("disp0GT.pfm"), scene.gt_left);
  stereo::writePfm(stage.stage("disp1GT.pfm"), scene.gt_right);
  const std::string calib_path = stage.stage("calib.txt");
  std::ofstream calib(calib_path);
  calib << calibText(scene);
  calib.close();
  if (!calib) throw stereo::InputError("cannot write '" + stage.dir() + "/calib.txt'");
  stage.commit();
}

}  // namespace scenegen
