// LineBuffer alone: the column of pixel (x, y) appears exactly LineBuffer::kLatency cycles after its slot, holds
// rows y - w + 1 .. y of column x, and stays put through slots that bring no pixel.
#include <gtest/gtest.h>

#include "block_harness.hpp"
#include "line_buffer.hpp"

namespace {

constexpr int kWidth = 7, kRows = 6, kWindow = 5;
std::uint8_t pixel(int x, int y) { return static_cast<std::uint8_t>(1 + x + 16 * y); }

TEST(LineBuffer, ColumnAfterTwoCyclesWithThePreviousRows) {
  stereo::PipelineConfig config;
  config.sad.window = kWindow;
  config.sad.disparities = 2;
  config.parallel_units = 2;
  config.max_width = 8;
  // Raster order, with an empty slot after every third pixel.
  std::vector<rtl::Slot> script;
  std::vector<std::pair<int, int>> where;  // (x, y) of script[i], (-1, -1) for an empty slot
  for (int y = 0; y < kRows; ++y)
    for (int x = 0; x < kWidth; ++x) {
      rtl::Slot s;
      s.work = s.new_column = true;
      s.column = static_cast<std::uint16_t>(x);
      s.right_px = pixel(x, y);
      script.push_back(s);
      where.emplace_back(x, y);
      if ((x + y) % 3 == 0) {
        script.emplace_back();
        where.emplace_back(-1, -1);
      }
    }
  sc_core::sc_clock clk("clk", harness::period());
  sc_core::sc_signal<bool> reset("reset");
  sc_core::sc_signal<rtl::Slot> slot("slot");
  sc_core::sc_signal<rtl::ColumnBeat> column("column");
  harness::Driver<rtl::Slot> driver("driver", script);
  rtl::LineBuffer lb("lb", config, rtl::Image::kRight);
  harness::Recorder<rtl::ColumnBeat> recorder("recorder");
  driver.clk(clk);
  driver.out(slot);
  lb.clk(clk);
  lb.reset(reset);
  lb.slot_in(slot);
  lb.column_out(column);
  recorder.clk(clk);
  recorder.in(column);
  sc_core::sc_start(harness::period() * static_cast<double>(script.size() + 8));

  const std::size_t k = rtl::LineBuffer::kLatency;
  ASSERT_EQ(k, 2u);
  ASSERT_GE(recorder.recorded.size(), script.size() + 1 + k);
  int checked = 0;
  std::pair<int, int> last{-1, -1};
  for (std::size_t i = 0; i < script.size(); ++i) {
    const rtl::ColumnBeat& out = recorder.recorded[i + 1 + k];
    ASSERT_EQ(out.slot, script[i]) << "slot " << i << " not delayed by exactly " << k << " cycles";
    const auto [x, y] = where[i].first >= 0 ? where[i] : last;
    if (where[i].first >= 0) last = where[i];
    if (x < 0) continue;
    for (int r = 0; r < kWindow; ++r) {
      const int row = y - (kWindow - 1) + r;
      if (row < 0) continue;  // rows before the first: whatever the RAM held (zero here)
      ASSERT_EQ(out.px[static_cast<std::size_t>(r)], pixel(x, row)) << "x=" << x << " y=" << y << " r=" << r;
      ++checked;
    }
    for (std::size_t lane = kWindow; lane < out.px.size(); ++lane) ASSERT_EQ(out.px[lane], 0);
  }
  EXPECT_GT(checked, kWidth * kRows * 2);
  EXPECT_EQ(lb.footprint().bits, 8LL * (kWindow - 1) * 8);
}

}  // namespace
