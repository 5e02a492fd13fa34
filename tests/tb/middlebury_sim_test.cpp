// The SystemC model on every Middlebury scene in ../shared/middlebury: bit-exact with the golden model at w = 9
// with each scene's suggested disparity count (P = D), and on teddy time-multiplexed (P = 16); in the OpenCV mode
// (cv::StereoBM's defaults) bit-exact with the golden model and with cv::StereoBM, on cones also with P = 16.
// Skips cleanly when the folder is absent.
#include <gtest/gtest.h>

#include "golden/bm.hpp"
#include "golden/opencv_bm.hpp"
#include "sim_support.hpp"
#include "stereo/image_io.hpp"
#include "stereo/scenes.hpp"

namespace {


// opencv_mode: cv::StereoBM's defaults (window 21) instead of plain SAD at window 9.
void runScene(const std::string& name, int units, bool opencv_mode = false) {
  const std::optional<stereo::Scene> scene = stereo::findSharedScene(name);
  if (!scene) GTEST_SKIP() << "no ../shared/middlebury (or no scene " << name << ")";
  tb::SimOptions options;
  const int d = scene->num_disparities;
  options.config = simtest::pipeline(opencv_mode ? 21 : 9, d, units == 0 ? d : units, 1024);
  if (opencv_mode) options.config.mode = stereo::Mode::kOpenCvBm;
  const cv::Mat1b left = stereo::loadGray(scene->left), right = stereo::loadGray(scene->right);
  const stereo::DisparityMap expected = opencv_mode ? golden::computeBm(left, right, options.config.bmConfig())
                                                    : golden::computeSad(left, right, options.config.sad);
  std::vector<tb::Frame> frames{tb::Frame{left, right, expected}};
  const tb::SimResult r = tb::runSimulation(options, frames);
  simtest::expectVerified(r);
  simtest::expectTimingFormulas(r, options.config, left.cols, left.rows);
  EXPECT_EQ(r.compared_pixels, static_cast<long long>(left.total()));
  if (opencv_mode) {
    const golden::BmResult opencv =
        golden::runStereoBM(left, right, golden::toBmParams(options.config.bmConfig()));
    EXPECT_EQ(stereo::DisparityMap::mismatches(r.outputs[0], opencv.map), 0) << "against cv::StereoBM";
  }
}

class MiddleburySim : public ::testing::TestWithParam<const char*> {};

TEST_P(MiddleburySim, BitExactWithGolden) { runScene(GetParam(), 0); }

TEST_P(MiddleburySim, OpenCvModeBitExactWithStereoBM) { runScene(GetParam(), 0, true); }

INSTANTIATE_TEST_SUITE_P(Scenes, MiddleburySim,
                         ::testing::Values("tsukuba", "venus", "teddy", "cones", "Art", "Aloe", "Baby1",
                                           "Adirondack-Q", "Motorcycle-Q"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';  // test names: letters, digits, underscores
                           return n;
                         });

TEST(MiddleburySimMultiplexed, TeddyWithSixteenUnits) { runScene("teddy", 16); }

TEST(MiddleburySimMultiplexed, ConesOpenCvModeWithSixteenUnits) { runScene("cones", 16, true); }

}  // namespace
