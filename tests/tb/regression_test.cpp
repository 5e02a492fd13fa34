// The regression: every named configuration, streamed through the SystemC model and checked against the golden
// model at every pixel (value and validity), with latency, cycles per frame and steady state equal to the
// documented formulas. One simulation per test process (ctest runs each case on its own).
#include <gtest/gtest.h>

#include "regression_configs.hpp"

namespace {

class Regression : public ::testing::TestWithParam<simtest::NamedConfig> {};

TEST_P(Regression, BitExactWithGoldenAndTimingAsDocumented) {
  const simtest::NamedConfig& nc = GetParam();
  tb::SimOptions options;
  options.config = simtest::pipeline(nc.window, nc.disparities, nc.units, 512);
  options.seed = 11;
  std::vector<tb::Frame> frames;
  for (int f = 0; f < nc.frames; ++f)
    frames.push_back(simtest::makeFrame(nc.scene, nc.width, nc.height, 5 + static_cast<std::uint32_t>(f),
                                        options.config.sad));
  const tb::SimResult r = tb::runSimulation(options, frames);
  simtest::expectVerified(r);
  simtest::expectTimingFormulas(r, options.config, nc.width, nc.height);
  EXPECT_EQ(r.compared_pixels, static_cast<long long>(nc.frames) * nc.width * nc.height);
  // The scenes exercise the valid region: at least one valid pixel per frame.
  for (const stereo::DisparityMap& m : r.outputs) EXPECT_GT(cv::countNonZero(m.valid), 0);
  if (nc.scene == simtest::SceneKind::kFlat) {
    // All costs tie: every valid pixel must be D - 1 (ties to the larger disparity).
    const stereo::DisparityMap& m = r.outputs.front();
    for (int y = 0; y < m.value.rows; ++y)
      for (int x = 0; x < m.value.cols; ++x)
        if (m.valid(y, x)) {
          ASSERT_EQ(m.value(y, x), nc.disparities - 1);
        }
  }
}

INSTANTIATE_TEST_SUITE_P(Named, Regression, ::testing::ValuesIn(simtest::regressionConfigs()),
                         [](const ::testing::TestParamInfo<simtest::NamedConfig>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
