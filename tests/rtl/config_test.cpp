// The parameter type: constraints with clear messages, derived widths, block latencies summed into the timing
// formulas.
#include <gtest/gtest.h>

#include <string>

#include "../support/pipeline_config.hpp"
#include "stereo/config.hpp"
#include "timing.hpp"

namespace {

std::string reason(const stereo::PipelineConfig& c) {
  try {
    c.validate();
  } catch (const stereo::ConfigError& e) {
    return e.what();
  }
  return "";
}

using testcfg::pipeline;

TEST(PipelineConfig, RejectsEachBadParameterWithItsName) {
  EXPECT_EQ(reason(pipeline(9, 64, 64)), "");
  EXPECT_NE(reason(pipeline(8, 64, 64)).find("window must be odd"), std::string::npos);
  EXPECT_NE(reason(pipeline(1, 64, 64)).find("window"), std::string::npos);
  EXPECT_NE(reason(pipeline(33, 64, 64)).find("window"), std::string::npos);
  EXPECT_NE(reason(pipeline(9, 0, 1)).find("disparities"), std::string::npos);
  EXPECT_NE(reason(pipeline(9, 257, 257)).find("disparities"), std::string::npos);
  EXPECT_NE(reason(pipeline(9, 64, 48)).find("parallel-units must divide"), std::string::npos);
  EXPECT_NE(reason(pipeline(9, 64, 0)).find("parallel-units"), std::string::npos);
  EXPECT_NE(reason(pipeline(9, 64, 64, 50)).find("max-width"), std::string::npos);
}

TEST(PipelineConfig, FrameChecks) {
  const stereo::PipelineConfig c = pipeline(9, 64, 16, 640);
  EXPECT_NO_THROW(c.validateFrame(73, 9));
  EXPECT_THROW(c.validateFrame(72, 9), stereo::ConfigError);   // narrower than D + w
  EXPECT_THROW(c.validateFrame(100, 8), stereo::ConfigError);  // shorter than the window
  EXPECT_THROW(c.validateFrame(641, 100), stereo::ConfigError);  // wider than the line buffers
  EXPECT_THROW(c.validateFrame(0, 0), stereo::ConfigError);
}

TEST(PipelineConfig, DerivedWidths) {
  const stereo::PipelineConfig c = pipeline(9, 64, 16);
  EXPECT_EQ(c.sweeps(), 4);
  EXPECT_EQ(c.costBits(), 15);       // 81 x 255 = 20,655 < 2^15
  EXPECT_EQ(c.columnCostBits(), 12); // 9 x 255 = 2,295 < 2^12
  EXPECT_EQ(c.disparityBits(), 6);
  EXPECT_EQ(c.wtaLevels(), 4);
  EXPECT_EQ(pipeline(3, 1, 1).wtaLevels(), 0);
  EXPECT_EQ(pipeline(3, 48, 48).wtaLevels(), 6);
  EXPECT_EQ(pipeline(31, 256, 256).costBits(), 18);  // 961 x 255 = 245,055 < 2^18
}

TEST(Timing, FormulasFollowTheBlockLatencies) {
  // FrameController 2 + LineBuffer 2 + SadArray 3 + WtaTree (levels + 1) + DisparityOutput 1.
  EXPECT_EQ(rtl::Timing::pipelineLatency(pipeline(9, 64, 64)), 15);
  EXPECT_EQ(rtl::Timing::pipelineLatency(pipeline(9, 64, 16)), 13);
  EXPECT_EQ(rtl::Timing::latencyCycles(pipeline(9, 64, 16)), 13 + 3 * 3);
  EXPECT_EQ(rtl::Timing::steadyStateCyclesPerFrame(pipeline(9, 64, 64), 640, 480), 640LL * 480);
  EXPECT_EQ(rtl::Timing::steadyStateCyclesPerFrame(pipeline(9, 64, 16), 640, 480), 4LL * 640 * 480);
  EXPECT_EQ(rtl::Timing::cyclesPerFrame(pipeline(9, 64, 64), 640, 480), 640LL * 480 + 4 * 640 + 4 + 15 - 1);
  // The OpenCV mode adds the prefilter (2), the uniqueness check (1) and the sub-pixel divider (10), and the
  // prefilter's row and column of lag: 15 + 13 = 28, and 640 x 480 + 4 x 640 + 4 + 641 + 28 - 1.
  stereo::PipelineConfig bm = pipeline(9, 64, 64);
  bm.mode = stereo::Mode::kOpenCvBm;
  EXPECT_EQ(rtl::Timing::pipelineLatency(bm), 28);
  EXPECT_EQ(rtl::Timing::cyclesPerFrame(bm, 640, 480), 640LL * 480 + 4 * 640 + 4 + 641 + 28 - 1);
  // With P < D in the OpenCV mode a pixel also waits in the prefilter's FIFO (3 of its 4 places): (2 + 1 + 3) x 3.
  bm.parallel_units = 16;
  EXPECT_EQ(rtl::Timing::latencyCycles(bm), 26 + 6 * 3);
  // SGM adds SgmAggregation's D / P + 3 (collect, cells, sum, output register, and the pixel's later groups):
  // census c 5, w 3, D 64: 2 + 2 + 3 + 3 (CensusTransform) + 4 + 7 + 1 = 22 at P = 64; at P = 16, 4 + 3 = 7 and a
  // 4-level tree (5): 23, + 3 x 3 queued; the cycles per frame keep D / P slots per pixel.
  stereo::PipelineConfig sgm = pipeline(3, 64, 64);
  sgm.sad.cost = stereo::CostFunction::kCensus;
  sgm.sad.aggregation = stereo::Aggregation::kSgm;
  sgm.sad.sgm_paths = stereo::sgm_path::kAll;
  EXPECT_EQ(rtl::Timing::pipelineLatency(sgm), 22);
  EXPECT_EQ(rtl::Timing::steadyStateCyclesPerFrame(sgm, 640, 480), 640LL * 480);
  sgm.parallel_units = 16;
  EXPECT_EQ(rtl::Timing::pipelineLatency(sgm), 23);
  EXPECT_EQ(rtl::Timing::latencyCycles(sgm), 23 + 3 * 3);
}

}  // namespace
