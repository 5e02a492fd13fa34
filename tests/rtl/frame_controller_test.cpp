// FrameController's protocol checks, driving StereoTop's inputs with scripted beats: a pixel outside a frame, an
// endofpacket in the wrong place and an unsupported frame size each raise status_error with their own code.
#include <gtest/gtest.h>

#include <vector>

#include "block_harness.hpp"
#include "stereo_top.hpp"

namespace {

struct Beat {
  std::uint8_t px = 0;
  bool valid = false, sop = false, eop = false;
  std::uint16_t width = 0, height = 0;
  bool right_eop_flipped = false;  // the right input's endofpacket differs from the left's on this beat
};

// Presents one scripted beat per cycle on both inputs, holding a beat until it moves.
class ScriptedPair : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  rtl::StreamOut<std::uint8_t> left{"left_"}, right{"right_"};
  sc_core::sc_out<std::uint16_t> width{"width"}, height{"height"};
  ScriptedPair(sc_core::sc_module_name n, std::vector<Beat> script) : sc_module(n), script_(std::move(script)) {
    SC_HAS_PROCESS(ScriptedPair);
    SC_METHOD(tick);
    sensitive << clk.pos();
    dont_initialize();
  }

 private:
  void tick() {
    const bool valid = left.valid.read();
    if (valid && !(left.ready.read() && right.ready.read())) return;
    if (valid) ++next_;
    const Beat b = next_ < script_.size() ? script_[next_] : Beat{};
    for (rtl::StreamOut<std::uint8_t>* s : {&left, &right}) {
      s->data.write(b.px);
      s->valid.write(b.valid);
      s->sop.write(b.sop);
    }
    left.eop.write(b.eop);
    right.eop.write(b.eop != b.right_eop_flipped);
    width.write(b.width);
    height.write(b.height);
  }
  std::vector<Beat> script_;
  std::size_t next_ = 0;
};

// A w = 3, D = 4 frame of width x height beats; eop_at = index of the beat flagged endofpacket.
std::vector<Beat> frame(int width, int height, long long eop_at, bool with_sop = true) {
  std::vector<Beat> beats;
  for (long long i = 0; i < static_cast<long long>(width) * height; ++i)
    beats.push_back(Beat{static_cast<std::uint8_t>(i), true, with_sop && i == 0, i == eop_at,
                         static_cast<std::uint16_t>(width), static_cast<std::uint16_t>(height)});
  return beats;
}

// Runs the script through a StereoTop (both inputs carry the same beats, but for right_eop_flipped) and returns
// status_code at the end.
// The OpenCV mode (window 5, 16 disparities) puts the prefilters in front of the controller.
int statusWith(const stereo::PipelineConfig& config, const std::vector<Beat>& script, bool* error);

int statusAfter(const std::vector<Beat>& script, bool* error, bool opencv = false) {
  stereo::PipelineConfig config;
  config.sad.window = opencv ? 5 : 3;
  config.sad.disparities = opencv ? 16 : 4;
  config.parallel_units = 4;
  config.max_width = 64;
  if (opencv) config.mode = stereo::Mode::kOpenCvBm;
  return statusWith(config, script, error);
}

// SGM with the T path at window 1, D = P = 1: the narrowest frame the row memory takes is 4 wide
// (PipelineConfig::sgmMinWidth), narrower than the definition's 2.
stereo::PipelineConfig sgmTopConfig() {
  stereo::PipelineConfig config;
  config.sad.window = 1;
  config.sad.disparities = 1;
  config.parallel_units = 1;
  config.max_width = 64;
  config.sad.aggregation = stereo::Aggregation::kSgm;
  config.sad.sgm_paths = stereo::sgm_path::kTop;
  return config;
}

int statusWith(const stereo::PipelineConfig& config, const std::vector<Beat>& script, bool* error) {
  sc_core::sc_clock clk("clk", harness::period());
  sc_core::sc_signal<bool> reset("reset"), status_error("status_error");
  rtl::StreamWires<std::uint8_t> left("left_"), right("right_");
  rtl::DisparityWires disp("disp_");
  sc_core::sc_signal<std::uint8_t> status_code("status_code");
  sc_core::sc_signal<std::uint16_t> width("width"), height("height");
  ScriptedPair source("source", script);
  rtl::StereoTop dut("dut", config);
  source.clk(clk);
  source.left.bind(left);
  source.right.bind(right);
  source.width(width);
  source.height(height);
  dut.clk(clk);
  dut.reset(reset);
  dut.left.bind(left);
  dut.right.bind(right);
  dut.cfg_width(width);
  dut.cfg_height(height);
  dut.disp.bind(disp);
  dut.status_error(status_error);
  dut.status_code(status_code);
  disp.ready.write(true);
  sc_core::sc_start(harness::period() * static_cast<double>(script.size() * 2 + 100));
  *error = status_error.read();
  return status_code.read();
}

TEST(FrameControllerProtocol, CleanFrameRaisesNothing) {
  bool error = true;
  EXPECT_EQ(statusAfter(frame(16, 5, 16 * 5 - 1), &error), 0);
  EXPECT_FALSE(error);
}

TEST(FrameControllerProtocol, PixelOutsideAFrame) {
  bool error = false;
  EXPECT_EQ(statusAfter(frame(16, 5, 16 * 5 - 1, false), &error),
            static_cast<int>(rtl::ProtocolError::kMissingStartOfPacket));
  EXPECT_TRUE(error);
}

TEST(FrameControllerProtocol, EndOfPacketEarly) {
  bool error = false;
  EXPECT_EQ(statusAfter(frame(16, 5, 40), &error), static_cast<int>(rtl::ProtocolError::kEndOfPacketMismatch));
  EXPECT_TRUE(error);
}

TEST(FrameControllerProtocol, EndOfPacketMissing) {
  bool error = false;
  EXPECT_EQ(statusAfter(frame(16, 5, -1), &error), static_cast<int>(rtl::ProtocolError::kEndOfPacketMismatch));
  EXPECT_TRUE(error);
}

TEST(FrameControllerProtocol, EndOfPacketOnOneInputOnly) {
  // The left input is clean; the right one flags endofpacket early (beat 40), then not at the frame's last beat.
  bool error = false;
  std::vector<Beat> beats = frame(16, 5, 16 * 5 - 1);
  beats[40].right_eop_flipped = true;
  EXPECT_EQ(statusAfter(beats, &error), static_cast<int>(rtl::ProtocolError::kEndOfPacketMismatch));
  EXPECT_TRUE(error);
}

TEST(FrameControllerProtocol, EndOfPacketMissingOnTheRightInput) {
  bool error = false;
  std::vector<Beat> beats = frame(16, 5, 16 * 5 - 1);
  beats.back().right_eop_flipped = true;
  EXPECT_EQ(statusAfter(beats, &error), static_cast<int>(rtl::ProtocolError::kEndOfPacketMismatch));
  EXPECT_TRUE(error);
}

TEST(FrameControllerProtocol, UnsupportedFrameSize) {
  bool error = false;
  // Narrower than disparities + window = 7.
  EXPECT_EQ(statusAfter(frame(6, 5, 29), &error), static_cast<int>(rtl::ProtocolError::kUnsupportedFrameSize));
  EXPECT_TRUE(error);
}

TEST(FrameControllerProtocol, SgmRowPathFrameNarrowerThanItsMemoryTakes) {
  bool error = false;
  ASSERT_EQ(sgmTopConfig().sgmMinWidth(), 4);
  EXPECT_EQ(statusWith(sgmTopConfig(), frame(3, 4, 11), &error),
            static_cast<int>(rtl::ProtocolError::kUnsupportedFrameSize));
  EXPECT_TRUE(error);
}

TEST(FrameControllerProtocol, SgmRowPathNarrowestFrameRaisesNothing) {
  bool error = true;
  EXPECT_EQ(statusWith(sgmTopConfig(), frame(4, 4, 15), &error), 0);
  EXPECT_FALSE(error);
}

TEST(FrameControllerProtocol, StartOfPacketInsideAFrame) {
  bool error = false;
  std::vector<Beat> beats = frame(16, 5, 16 * 5 - 1);
  beats[20].sop = true;
  EXPECT_EQ(statusAfter(beats, &error), static_cast<int>(rtl::ProtocolError::kUnexpectedStartOfPacket));
  EXPECT_TRUE(error);
}

// The OpenCV mode's prefilters check the stream before the controller sees it (code 6, kUpstreamError), and a
// frame wider than the line buffers is dropped, never written past them.
TEST(FrameControllerProtocol, OpenCvModeCleanFrame) {
  bool error = true;
  EXPECT_EQ(statusAfter(frame(30, 8, 30 * 8 - 1), &error, true), 0);
  EXPECT_FALSE(error);
}

TEST(FrameControllerProtocol, OpenCvModeFrameWiderThanTheLineBuffers) {
  bool error = false;
  EXPECT_EQ(statusAfter(frame(100, 6, 100 * 6 - 1), &error, true),
            static_cast<int>(rtl::ProtocolError::kUpstreamError));
  EXPECT_TRUE(error);
}

TEST(FrameControllerProtocol, OpenCvModeEndOfPacketEarly) {
  bool error = false;
  EXPECT_EQ(statusAfter(frame(30, 8, 50), &error, true), static_cast<int>(rtl::ProtocolError::kUpstreamError));
  EXPECT_TRUE(error);
}

TEST(FrameControllerProtocol, OpenCvModePixelOutsideAFrame) {
  bool error = false;
  EXPECT_EQ(statusAfter(frame(30, 8, 30 * 8 - 1, false), &error, true),
            static_cast<int>(rtl::ProtocolError::kUpstreamError));
  EXPECT_TRUE(error);
}

}  // namespace
