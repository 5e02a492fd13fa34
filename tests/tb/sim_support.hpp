// Shared by the simulation tests: test scenes of several kinds, the golden reference for them, and the checks every
// simulation must pass (bit-exact, protocol-clean, timing equal to the documented formulas).
#pragma once

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "../support/pipeline_config.hpp"
#include "generator/scene_generator.hpp"
#include "golden/sad.hpp"
#include "testbench.hpp"
#include "timing.hpp"

namespace simtest {

enum class SceneKind {
  kSynthetic,  // the project's generator: textured planes, slanted surfaces, occlusions
  kNoise,      // independent random left and right: no structure, costs close together
  kFlat,       // constant images: every cost ties, the winner must be D - 1
  kStripes,    // vertical stripes of period 4 shifted by 3: ties at every fourth disparity
};

inline std::pair<cv::Mat1b, cv::Mat1b> makePair(SceneKind kind, int width, int height, std::uint32_t seed,
                                                int disparities) {
  switch (kind) {
    case SceneKind::kSynthetic: {
      scenegen::Params p;
      p.width = width;
      p.height = height;
      p.seed = seed;
      p.max_disparity = std::max(1, std::min(disparities - 1, width / 3));
      const scenegen::Scene s = scenegen::generate(p);
      return {s.left, s.right};
    }
    case SceneKind::kNoise: {
      std::mt19937 rng(seed);
      cv::Mat1b l(height, width), r(height, width);
      for (auto& v : l) v = static_cast<std::uint8_t>(rng() & 0xFF);
      for (auto& v : r) v = static_cast<std::uint8_t>(rng() & 0xFF);
      return {l, r};
    }
    case SceneKind::kFlat:
      return {cv::Mat1b(height, width, std::uint8_t{90}), cv::Mat1b(height, width, std::uint8_t{90})};
    case SceneKind::kStripes: {
      cv::Mat1b l(height, width), r(height, width);
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
          l(y, x) = static_cast<std::uint8_t>(((x % 4) * 60 + y) & 0xFF);
          r(y, x) = static_cast<std::uint8_t>((((x + 3) % 4) * 60 + y) & 0xFF);
        }
      return {l, r};
    }
  }
  return {};
}

inline tb::Frame makeFrame(SceneKind kind, int width, int height, std::uint32_t seed, const stereo::SadConfig& sad) {
  auto [l, r] = makePair(kind, width, height, seed, sad.disparities);
  return tb::Frame{l, r, golden::computeSad(l, r, sad)};
}

// One frame per (width, height) of `sizes`, seeds seed, seed + 1, ..., each with its golden map.
inline std::vector<tb::Frame> framesOf(const stereo::SadConfig& sad, const std::vector<std::pair<int, int>>& sizes,
                                       std::uint32_t seed, SceneKind kind = SceneKind::kSynthetic) {
  std::vector<tb::Frame> frames;
  for (auto [w, h] : sizes) frames.push_back(makeFrame(kind, w, h, seed++, sad));
  return frames;
}

// Bit-exact, clean, and every output pixel seen once.
inline void expectVerified(const tb::SimResult& r) {
  EXPECT_GT(r.compared_pixels, 0);
  EXPECT_EQ(r.golden_mismatches, 0);
  EXPECT_EQ(r.validity_mismatches, 0);
  EXPECT_EQ(r.dirty_invalid_beats, 0);
  EXPECT_EQ(r.missing_pixels, 0);
  EXPECT_TRUE(r.violations.empty()) << r.violations.front().interface_name << ": " << r.violations.front().rule
                                    << " at cycle " << r.violations.front().cycle;
  EXPECT_FALSE(r.dut_error) << "status code " << r.dut_error_code;
  EXPECT_FALSE(r.watchdog_fired);
  for (const tb::Mismatch& m : r.first_mismatches)
    ADD_FAILURE() << "frame " << m.frame << " (" << m.x << ", " << m.y << "): expected " << m.expected << ", got "
                  << m.got;
  EXPECT_TRUE(r.passed());
}

// With no gaps and no stalls: latency, cycles per frame and steady state equal the formulas exactly.
inline void expectTimingFormulas(const tb::SimResult& r, const stereo::PipelineConfig& c, int width, int height) {
  ASSERT_FALSE(r.timing.empty());
  EXPECT_EQ(r.timing[0].latency_min, rtl::Timing::latencyCycles(c));
  EXPECT_EQ(r.timing[0].latency_max, rtl::Timing::latencyCycles(c));
  EXPECT_EQ(r.cyclesPerFrame(), rtl::Timing::cyclesPerFrame(c, width, height));
  if (r.steadyStateMeasuredBackToBack()) {
    EXPECT_EQ(r.steadyStateCyclesPerFrame(), rtl::Timing::steadyStateCyclesPerFrame(c, width, height));
    for (std::size_t f = 1; f < r.timing.size(); ++f)
      EXPECT_EQ(r.timing[f].last_output - r.timing[f - 1].last_output,
                rtl::Timing::steadyStateCyclesPerFrame(c, width, height))
          << "frame " << f;
  }
}

// Two width x height frames back to back, no gaps or stalls: bit-exact, clean, every pixel compared and every
// timing formula measured. Returns the frames (with their golden maps) for further checks.
inline std::vector<tb::Frame> expectBackToBackFrames(const stereo::PipelineConfig& c, int width, int height,
                                                     std::uint32_t seed, tb::SimResult* result = nullptr) {
  tb::SimOptions options;
  options.config = c;
  std::vector<tb::Frame> frames = framesOf(c.sad, {{width, height}, {width, height}}, seed);
  const tb::SimResult r = tb::runSimulation(options, frames);
  expectVerified(r);
  expectTimingFormulas(r, c, width, height);
  EXPECT_EQ(r.compared_pixels, 2LL * width * height);
  if (result != nullptr) *result = r;
  return frames;
}

using testcfg::pipeline;

}  // namespace simtest
