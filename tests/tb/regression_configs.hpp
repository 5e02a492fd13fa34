// The named configurations of the regression: one line each, fed to the model and the golden model alike.
// Coverage: window {3, 5, 9, 15} (and the 31 limit), disparities {16, 64, 128} (and 1, 48, 256), parallel units
// {D, D / 4, a small value} (and non-powers of two), odd frame sizes, and scenes built to tie.
#pragma once

#include <string>
#include <vector>

#include "sim_support.hpp"

namespace simtest {

struct NamedConfig {
  const char* name;
  int window, disparities, units, width, height;
  SceneKind scene;
  int frames;
};

inline const std::vector<NamedConfig>& regressionConfigs() {
  static const std::vector<NamedConfig> kConfigs = {
      {"w3_d16_p16_150x33", 3, 16, 16, 150, 33, SceneKind::kSynthetic, 2},
      {"w3_d16_p4_333x97", 3, 16, 4, 333, 97, SceneKind::kSynthetic, 1},
      {"w3_d16_p1_150x33", 3, 16, 1, 150, 33, SceneKind::kSynthetic, 1},
      {"w5_d16_p16_333x97", 5, 16, 16, 333, 97, SceneKind::kSynthetic, 2},
      {"w5_d64_p64_150x33", 5, 64, 64, 150, 33, SceneKind::kSynthetic, 2},
      {"w5_d64_p16_333x97", 5, 64, 16, 333, 97, SceneKind::kSynthetic, 1},
      {"w5_d64_p2_150x33", 5, 64, 2, 150, 33, SceneKind::kSynthetic, 1},
      {"w9_d16_p4_150x33", 9, 16, 4, 150, 33, SceneKind::kSynthetic, 2},
      {"w9_d64_p64_333x97", 9, 64, 64, 333, 97, SceneKind::kSynthetic, 2},
      {"w9_d64_p16_333x97", 9, 64, 16, 333, 97, SceneKind::kSynthetic, 1},
      {"w9_d64_p4_150x33", 9, 64, 4, 150, 33, SceneKind::kSynthetic, 1},
      {"w9_d128_p128_333x97", 9, 128, 128, 333, 97, SceneKind::kSynthetic, 2},
      {"w9_d128_p32_150x33", 9, 128, 32, 150, 33, SceneKind::kSynthetic, 1},
      {"w9_d128_p8_150x33", 9, 128, 8, 150, 33, SceneKind::kSynthetic, 1},
      {"w15_d16_p16_150x33", 15, 16, 16, 150, 33, SceneKind::kSynthetic, 2},
      {"w15_d64_p64_333x97", 15, 64, 64, 333, 97, SceneKind::kSynthetic, 1},
      {"w15_d64_p16_150x33", 15, 64, 16, 150, 33, SceneKind::kSynthetic, 1},
      {"w15_d128_p128_150x33", 15, 128, 128, 150, 33, SceneKind::kSynthetic, 2},
      {"w15_d128_p32_333x97", 15, 128, 32, 333, 97, SceneKind::kSynthetic, 1},
      {"w15_d128_p4_150x33", 15, 128, 4, 150, 33, SceneKind::kSynthetic, 1},
      // Corners: the largest window, one disparity, 256 disparities, non-power-of-two units and trees.
      {"w31_d32_p32_161x41", 31, 32, 32, 161, 41, SceneKind::kSynthetic, 2},
      {"w3_d1_p1_64x9", 3, 1, 1, 64, 9, SceneKind::kNoise, 2},
      {"w3_d256_p256_300x21", 3, 256, 256, 300, 21, SceneKind::kSynthetic, 1},
      {"w7_d48_p48_201x61", 7, 48, 48, 201, 61, SceneKind::kSynthetic, 2},
      {"w7_d48_p12_201x61", 7, 48, 12, 201, 61, SceneKind::kSynthetic, 1},
      {"w5_d24_p3_99x31", 5, 24, 3, 99, 31, SceneKind::kSynthetic, 1},
      // Scenes built to tie and to confuse.
      {"w5_d16_p4_flat_64x17", 5, 16, 4, 64, 17, SceneKind::kFlat, 1},
      {"w5_d16_p16_stripes_64x17", 5, 16, 16, 64, 17, SceneKind::kStripes, 1},
      {"w9_d32_p8_stripes_99x21", 9, 32, 8, 99, 21, SceneKind::kStripes, 1},
      {"w9_d64_p64_noise_200x40", 9, 64, 64, 200, 40, SceneKind::kNoise, 1},
      // The smallest frame a configuration accepts: width D + w, height w.
      {"w9_d64_p64_min_73x9", 9, 64, 64, 73, 9, SceneKind::kNoise, 2},
  };
  return kConfigs;
}

}  // namespace simtest
