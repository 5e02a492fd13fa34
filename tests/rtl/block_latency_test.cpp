// Each block's latency measured alone, through its ports, and compared with the figure its header states: SadArray,
// FrameController, DisparityOutput and the OpenCV mode's PrefilterXSobel, TextureAccumulator, CostVectorStore,
// UniquenessChecker and SubpixelUnit. The harness (block_harness.hpp) writes script[i] at edge i, which the block
// samples at edge i + 1; a block of latency K shows its answer at recorded[i + 1 + K]. Slots are made unique (column
// and group), so each output is found by its slot and its delay read off. Each test also checks a few outputs
// against values worked out by hand. One simulation per test process.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <vector>

#include "../support/pipeline_config.hpp"
#include "block_harness.hpp"
#include "cost_vector_store.hpp"
#include "disparity_output.hpp"
#include "frame_controller.hpp"
#include "prefilter_xsobel.hpp"
#include "sad_array.hpp"
#include "subpixel_unit.hpp"
#include "texture_accumulator.hpp"
#include "uniqueness_checker.hpp"
#include "wta_tree.hpp"

namespace {

using harness::period;

// The delays (recorded index - (script index + 1)) at which each working input slot reappears on the output.
template <typename Out>
std::set<long long> slotDelays(const std::vector<rtl::Slot>& in, const std::vector<Out>& out) {
  std::set<long long> delays;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (!in[i].work) continue;
    long long found = -1;
    for (std::size_t j = i + 1; j < out.size() && found < 0; ++j)
      if (out[j].slot == in[i]) found = static_cast<long long>(j) - static_cast<long long>(i + 1);
    delays.insert(found);  // -1: never came out
  }
  return delays;
}

rtl::Slot workSlot(int column, int group) {
  rtl::Slot s;
  s.work = true;
  s.new_column = group == 0;
  s.column = static_cast<std::uint16_t>(column);
  s.group = static_cast<std::uint16_t>(group);
  return s;
}

rtl::ColumnBeat columnOf(const rtl::Slot& s, int window, std::uint8_t value) {
  rtl::ColumnBeat b;
  b.slot = s;
  for (int r = 0; r < window; ++r) b.px[static_cast<std::size_t>(r)] = value;
  return b;
}

// Pixels x = 0 .. n - 1, D / P groups each, an empty slot after every fifth.
std::vector<rtl::Slot> sweepSlots(int pixels, int groups) {
  std::vector<rtl::Slot> slots;
  for (int x = 0; x < pixels; ++x) {
    for (int g = 0; g < groups; ++g) slots.push_back(workSlot(x, g));
    if (x % 5 == 4) slots.emplace_back();
  }
  return slots;
}

TEST(BlockLatency, SadArray) {
  // w = 3, D = 8, P = 4: two groups per pixel. Left pixels all 50, right all 47: once the window registers hold
  // w + d columns, every cost is w x w x 3 = 27.
  const stereo::PipelineConfig config = testcfg::pipeline(3, 8, 4, 64);
  const std::vector<rtl::Slot> slots = sweepSlots(20, 2);
  std::vector<rtl::ColumnBeat> left, right;
  for (const rtl::Slot& s : slots) {
    left.push_back(columnOf(s, 3, 50));
    right.push_back(columnOf(s, 3, 47));
  }
  sc_core::sc_clock clk("clk", period());
  sc_core::sc_signal<bool> reset("reset");
  sc_core::sc_signal<rtl::ColumnBeat> l("l"), r("r");
  sc_core::sc_signal<rtl::CostBeat> costs("costs");
  harness::Driver<rtl::ColumnBeat> dl("dl", left), dr("dr", right);
  rtl::SadArray sad("sad", config);
  harness::Recorder<rtl::CostBeat> rec("rec");
  dl.clk(clk), dl.out(l), dr.clk(clk), dr.out(r);
  sad.clk(clk), sad.reset(reset), sad.left_column(l), sad.right_column(r), sad.costs(costs);
  rec.clk(clk), rec.in(costs);
  sc_core::sc_start(period() * static_cast<double>(slots.size() + 10));

  EXPECT_EQ(slotDelays(slots, rec.recorded), std::set<long long>{rtl::SadArray::kLatency});
  EXPECT_EQ(rtl::SadArray::kLatency, 3);
  // The last pixel (x = 19): both groups, every unit 27.
  for (std::size_t i = slots.size() - 2; i < slots.size(); ++i) {
    const rtl::CostBeat& out = rec.recorded[i + 1 + rtl::SadArray::kLatency];
    ASSERT_EQ(out.slot, slots[i]);
    ASSERT_EQ(out.cost.size(), 4u);
    for (std::uint32_t c : out.cost) EXPECT_EQ(c, 27u);
  }
}

TEST(BlockLatency, TextureAccumulator) {
  // OpenCV mode, w = 5, cap 31; left pixels all 40: once w columns are in, T = w x w x |40 - 31| = 225.
  stereo::PipelineConfig config = testcfg::pipeline(5, 16, 8, 64);
  config.mode = stereo::Mode::kOpenCvBm;
  const std::vector<rtl::Slot> slots = sweepSlots(12, 2);
  std::vector<rtl::ColumnBeat> left;
  for (const rtl::Slot& s : slots) left.push_back(columnOf(s, 5, 40));
  sc_core::sc_clock clk("clk", period());
  sc_core::sc_signal<bool> reset("reset");
  sc_core::sc_signal<rtl::ColumnBeat> l("l");
  sc_core::sc_signal<rtl::TextureBeat> texture("texture");
  harness::Driver<rtl::ColumnBeat> dl("dl", left);
  rtl::TextureAccumulator acc("acc", config);
  harness::Recorder<rtl::TextureBeat> rec("rec");
  dl.clk(clk), dl.out(l);
  acc.clk(clk), acc.reset(reset), acc.left_column(l), acc.texture(texture);
  rec.clk(clk), rec.in(texture);
  sc_core::sc_start(period() * static_cast<double>(slots.size() + 10));

  EXPECT_EQ(slotDelays(slots, rec.recorded), std::set<long long>{rtl::TextureAccumulator::kLatency});
  EXPECT_EQ(rtl::TextureAccumulator::kLatency, rtl::SadArray::kLatency);  // aligned with the costs
  const std::size_t last = slots.size() - 2;  // x = 11, group 0
  ASSERT_EQ(rec.recorded[last + 1 + rtl::TextureAccumulator::kLatency].slot, slots[last]);
  EXPECT_EQ(rec.recorded[last + 1 + rtl::TextureAccumulator::kLatency].texture, 225u);
}

TEST(BlockLatency, CostVectorStoreMatchesTheTree) {
  // P = 4, D = 8: the tree has ceil(log2 4) = 2 levels, latency 3; the pixel's 8 costs are complete with its
  // second group, the texture latched with its first.
  stereo::PipelineConfig config = testcfg::pipeline(5, 8, 4, 64);
  config.mode = stereo::Mode::kOpenCvBm;
  const std::vector<rtl::Slot> slots = sweepSlots(6, 2);
  std::vector<rtl::CostBeat> costs;
  std::vector<rtl::TextureBeat> textures;
  for (const rtl::Slot& s : slots) {
    rtl::CostBeat c;
    c.slot = s;
    for (int u = 0; u < 4; ++u) c.cost.push_back(100u * s.column + 4u * s.group + static_cast<std::uint32_t>(u));
    costs.push_back(c);
    textures.push_back(rtl::TextureBeat{s, s.group == 0 ? 1000u + s.column : 7u});
  }
  sc_core::sc_clock clk("clk", period());
  sc_core::sc_signal<bool> reset("reset");
  sc_core::sc_signal<rtl::CostBeat> c("c");
  sc_core::sc_signal<rtl::TextureBeat> t("t");
  sc_core::sc_signal<rtl::PixelCostsBeat> out("out");
  harness::Driver<rtl::CostBeat> dc("dc", costs);
  harness::Driver<rtl::TextureBeat> dt("dt", textures);
  rtl::CostVectorStore store("store", config);
  harness::Recorder<rtl::PixelCostsBeat> rec("rec");
  dc.clk(clk), dc.out(c), dt.clk(clk), dt.out(t);
  store.clk(clk), store.reset(reset), store.costs(c), store.texture(t), store.pixel_costs(out);
  rec.clk(clk), rec.in(out);
  sc_core::sc_start(period() * static_cast<double>(slots.size() + 10));

  const long long k = rtl::WtaTree::latency(config);
  EXPECT_EQ(k, 3);
  EXPECT_EQ(slotDelays(slots, rec.recorded), std::set<long long>{k});
  for (std::size_t i = 0; i < slots.size(); ++i) {
    if (!slots[i].work || slots[i].group != 1) continue;
    const rtl::PixelCostsBeat& p = rec.recorded[i + 1 + static_cast<std::size_t>(k)];
    ASSERT_EQ(p.cost.size(), 8u);
    for (std::uint32_t d = 0; d < 8; ++d) EXPECT_EQ(p.cost[d], 100u * slots[i].column + d) << "column " << slots[i].column;
    EXPECT_EQ(p.texture, 1000u + slots[i].column);
  }
}

TEST(BlockLatency, UniquenessChecker) {
  // D = 8, uniqueness ratio 15: winner d = 4 with cost 100, threshold 115. Pixel a: every other cost 200 except
  // d +- 1 (110, ignored): kept. Pixel b: disparity 1 costs 115 (<= threshold): rejected.
  stereo::PipelineConfig config = testcfg::pipeline(5, 8, 8, 64);
  config.mode = stereo::Mode::kOpenCvBm;
  config.bm.uniqueness_ratio = 15;
  config.bm.texture_threshold = 0;
  std::vector<rtl::WinnerBeat> winners;
  std::vector<rtl::PixelCostsBeat> costs;
  std::vector<rtl::Slot> slots;
  for (int x = 0; x < 10; ++x) {
    rtl::Slot s = workSlot(x, 0);
    s.emit = s.emit_from_work = true;
    slots.push_back(s);
    winners.push_back(rtl::WinnerBeat{s, 4, 100});
    rtl::PixelCostsBeat p;
    p.slot = s;
    p.cost = {200, 200, 200, 110, 100, 120, 200, 200};
    if (x % 2 == 1) p.cost[1] = 115;
    costs.push_back(p);
  }
  sc_core::sc_clock clk("clk", period());
  sc_core::sc_signal<bool> reset("reset");
  sc_core::sc_signal<rtl::WinnerBeat> w("w");
  sc_core::sc_signal<rtl::PixelCostsBeat> p("p");
  sc_core::sc_signal<rtl::CheckedBeat> out("out");
  harness::Driver<rtl::WinnerBeat> dw("dw", winners);
  harness::Driver<rtl::PixelCostsBeat> dp("dp", costs);
  rtl::UniquenessChecker checker("checker", config);
  harness::Recorder<rtl::CheckedBeat> rec("rec");
  dw.clk(clk), dw.out(w), dp.clk(clk), dp.out(p);
  checker.clk(clk), checker.reset(reset), checker.winner(w), checker.pixel_costs(p), checker.checked(out);
  rec.clk(clk), rec.in(out);
  sc_core::sc_start(period() * static_cast<double>(slots.size() + 6));

  // The rejection changes out_invalid: compare slots without it.
  std::vector<rtl::CheckedBeat> seen = rec.recorded;
  for (rtl::CheckedBeat& b : seen) b.slot.out_invalid = false;
  EXPECT_EQ(slotDelays(slots, seen), std::set<long long>{rtl::UniquenessChecker::kLatency});
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const rtl::CheckedBeat& c = rec.recorded[i + 1 + rtl::UniquenessChecker::kLatency];
    EXPECT_EQ(c.disparity, 4);
    EXPECT_EQ(c.best, 100u);
    EXPECT_EQ(c.prev, 110u);
    EXPECT_EQ(c.next, 120u);
    EXPECT_EQ(c.slot.out_invalid, i % 2 == 1) << "pixel " << i;
  }
}

TEST(BlockLatency, SubpixelUnit) {
  // D = 16. d = 5, p = 10, m = 4, n = 20: den = 10 + 20 - 8 + 10 = 32, frac = 256 (10 - 20) / 32 = -80,
  // code = (256 x 5 - 80 + 15) >> 4 = 1215 >> 4 = 75. At d = 0 and d = 15 frac = 0: codes 0 and (3840 + 15) >> 4
  // = 240. d = 7, p = n = 9, m = 3: den = 12, frac = 0, code = (1792 + 15) >> 4 = 112.
  stereo::PipelineConfig config = testcfg::pipeline(5, 16, 16, 64);
  config.mode = stereo::Mode::kOpenCvBm;
  struct Case {
    std::uint16_t d;
    std::uint32_t p, m, n;
    std::uint16_t code;
  };
  const std::vector<Case> cases{{5, 10, 4, 20, 75}, {0, 0, 4, 9, 0}, {15, 9, 4, 0, 240}, {7, 9, 3, 9, 112}};
  std::vector<rtl::CheckedBeat> script;
  std::vector<rtl::Slot> slots;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    rtl::Slot s = workSlot(static_cast<int>(i), 0);
    s.emit = s.emit_from_work = true;
    slots.push_back(s);
    script.push_back(rtl::CheckedBeat{s, cases[i].d, cases[i].m, cases[i].p, cases[i].n});
    script.emplace_back();
    slots.emplace_back();
  }
  sc_core::sc_clock clk("clk", period());
  sc_core::sc_signal<bool> reset("reset");
  sc_core::sc_signal<rtl::CheckedBeat> in("in");
  sc_core::sc_signal<rtl::WinnerBeat> out("out");
  harness::Driver<rtl::CheckedBeat> driver("driver", script);
  rtl::SubpixelUnit unit("unit", config);
  harness::Recorder<rtl::WinnerBeat> rec("rec");
  driver.clk(clk), driver.out(in);
  unit.clk(clk), unit.reset(reset), unit.checked(in), unit.winner(out);
  rec.clk(clk), rec.in(out);
  sc_core::sc_start(period() * static_cast<double>(script.size() + 16));

  EXPECT_EQ(rtl::SubpixelUnit::kLatency, 10);
  EXPECT_EQ(slotDelays(slots, rec.recorded), std::set<long long>{rtl::SubpixelUnit::kLatency});
  for (std::size_t i = 0; i < cases.size(); ++i)
    EXPECT_EQ(rec.recorded[2 * i + 1 + rtl::SubpixelUnit::kLatency].disparity, cases[i].code) << "case " << i;
}

TEST(BlockLatency, DisparityOutputAndItsCredits) {
  // Four output pixels pushed back to back into an empty FIFO with the sink ready: each is on the port (and
  // accepted) kLatency = 1 cycle after the edge that pushed it. Then two more while the sink holds ready low for
  // 4 cycles: they wait in order; each accepted beat returns one credit at the next edge.
  const int n = 6;
  std::vector<rtl::WinnerBeat> script(20);
  std::vector<bool> ready(20, true);
  for (int i = 0; i < n; ++i) {
    rtl::WinnerBeat& b = script[static_cast<std::size_t>(i < 4 ? i : i + 4)];
    b.slot = workSlot(i, 0);
    b.slot.emit = b.slot.emit_from_work = true;
    b.slot.out_sop = i == 0;
    b.slot.out_eop = i == n - 1;
    b.disparity = static_cast<std::uint16_t>(10 + i);
  }
  for (int e = 9; e < 13; ++e) ready[static_cast<std::size_t>(e)] = false;  // written at edges 9..12
  sc_core::sc_clock clk("clk", period());
  sc_core::sc_signal<bool> reset("reset"), credit("credit"), overflow("overflow");
  sc_core::sc_signal<rtl::WinnerBeat> w("w");
  rtl::DisparityWires disp("disp_");
  harness::Driver<rtl::WinnerBeat> dw("dw", script);
  harness::Driver<bool> dr("dr", ready);
  rtl::DisparityOutput output("output", 4);
  harness::Recorder<bool> rv("rv"), rr("rr"), rc("rc"), rs("rs"), re("re");
  harness::Recorder<std::uint16_t> rd("rd");
  dw.clk(clk), dw.out(w), dr.clk(clk), dr.out(disp.ready);
  output.clk(clk), output.reset(reset), output.winner(w), output.disp.bind(disp), output.credit_return(credit),
      output.overflow(overflow);
  rv.clk(clk), rv.in(disp.valid), rr.clk(clk), rr.in(disp.ready), rc.clk(clk), rc.in(credit), rs.clk(clk);
  rs.in(disp.sop), re.clk(clk), re.in(disp.eop), rd.clk(clk), rd.in(disp.data);
  sc_core::sc_start(period() * 24.0);

  // Accepted beats: edges with valid and ready, in order.
  std::vector<std::size_t> moved;
  for (std::size_t e = 0; e < rv.recorded.size(); ++e)
    if (rv.recorded[e] && rr.recorded[e]) moved.push_back(e);
  ASSERT_EQ(moved.size(), static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const std::size_t e = moved[static_cast<std::size_t>(i)];
    EXPECT_EQ(rd.recorded[e], 10 + i);
    EXPECT_EQ(rs.recorded[e], i == 0);
    EXPECT_EQ(re.recorded[e], i == n - 1);
    EXPECT_TRUE(rc.recorded[e + 1]) << "no credit after beat " << i;
  }
  // Back to back into an empty FIFO: script[i] accepted at edge i + 1 + 1.
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(moved[i], i + 1 + rtl::DisparityOutput::kLatency);
  EXPECT_EQ(rtl::DisparityOutput::kLatency, 1);
  // Under back-pressure (ready low at edges 10..13) the two later pixels wait and leave right after.
  EXPECT_EQ(moved[4], 14u);
  EXPECT_EQ(moved[5], 15u);
  long long credits = 0;
  for (bool c : rc.recorded) credits += c ? 1 : 0;
  EXPECT_EQ(credits, n);
  EXPECT_FALSE(overflow.read());
}

TEST(BlockLatency, DisparityOutputOverflowIsSticky) {
  // Depth 2, sink never ready: the third push finds the FIFO full.
  std::vector<rtl::WinnerBeat> script(3);
  for (int i = 0; i < 3; ++i) {
    script[static_cast<std::size_t>(i)].slot = workSlot(i, 0);
    script[static_cast<std::size_t>(i)].slot.emit = true;
  }
  sc_core::sc_clock clk("clk", period());
  sc_core::sc_signal<bool> reset("reset"), credit("credit"), overflow("overflow");
  sc_core::sc_signal<rtl::WinnerBeat> w("w");
  rtl::DisparityWires disp("disp_");
  harness::Driver<rtl::WinnerBeat> dw("dw", script);
  rtl::DisparityOutput output("output", 2);
  harness::Recorder<bool> ro("ro");
  dw.clk(clk), dw.out(w);
  output.clk(clk), output.reset(reset), output.winner(w), output.disp.bind(disp), output.credit_return(credit),
      output.overflow(overflow);
  ro.clk(clk), ro.in(overflow);
  sc_core::sc_start(period() * 10.0);
  // Pushes at edges 1, 2, 3; the third overflows, seen from edge 4 on and held.
  EXPECT_FALSE(ro.recorded[3]);
  for (std::size_t e = 4; e < ro.recorded.size(); ++e) EXPECT_TRUE(ro.recorded[e]) << "edge " << e;
  EXPECT_TRUE(disp.valid.read());
}

// Presents the same raster frame on both inputs, one beat per cycle, holding a beat until both readies take it;
// records the edge at which each beat moved.
class FrameSource : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  rtl::StreamOut<std::uint8_t> left{"left_"}, right{"right_"};
  sc_core::sc_out<std::uint16_t> width{"width"}, height{"height"};
  std::vector<long long> moved;  // edge of beat k
  FrameSource(sc_core::sc_module_name n, int w, int h, std::vector<std::uint8_t> px)
      : sc_module(n), w_(w), h_(h), px_(std::move(px)) {
    SC_HAS_PROCESS(FrameSource);
    SC_METHOD(tick);
    sensitive << clk.pos();
    dont_initialize();
  }

 private:
  void tick() {
    const bool valid = left.valid.read();
    const bool taken = left.ready.read() && right.ready.read();
    if (valid && taken) {
      moved.push_back(edge_);
      ++next_;
    }
    ++edge_;
    const long long n = static_cast<long long>(w_) * h_;
    if (valid && !taken) return;
    const bool any = next_ < n;
    for (rtl::StreamOut<std::uint8_t>* s : {&left, &right}) {
      s->valid.write(any);
      s->data.write(any ? px_[static_cast<std::size_t>(next_)] : 0);
      s->sop.write(any && next_ == 0);
      s->eop.write(any && next_ == n - 1);
    }
    width.write(static_cast<std::uint16_t>(w_));
    height.write(static_cast<std::uint16_t>(h_));
  }
  int w_, h_;
  std::vector<std::uint8_t> px_;
  long long next_ = 0;
  long long edge_ = 0;
};

TEST(BlockLatency, FrameControllerSlotsTagsAndFlush) {
  // w = 3 (r = 1), D = P = 4, one 9 x 5 frame. Each accepted pixel pair is in a slot (new_column, its column and
  // pixels) kLatency = 2 cycles later. Output pixel k - (r W + r) leaves with pixel k's slot, the last r W + r in
  // flush slots after it; valid iff 1 <= yc < 4 and D - 1 + r = 4 <= xc < 8 (worked by hand: 3 rows x 4 columns).
  const int w = 9, h = 5;
  const stereo::PipelineConfig config = testcfg::pipeline(3, 4, 4, 16);
  std::vector<std::uint8_t> px;
  for (int k = 0; k < w * h; ++k) px.push_back(static_cast<std::uint8_t>(3 * k + 1));
  sc_core::sc_clock clk("clk", period());
  sc_core::sc_signal<bool> reset("reset"), credit("credit"), overflow("overflow"), upstream("upstream"),
      error("error");
  rtl::StreamWires<std::uint8_t> left("left_"), right("right_");
  sc_core::sc_signal<std::uint8_t> code("code");
  sc_core::sc_signal<std::uint16_t> fw("fw"), fh("fh");
  sc_core::sc_signal<rtl::Slot> slot("slot");
  FrameSource source("source", w, h, px);
  rtl::FrameController fc("fc", config, 64);
  harness::Recorder<rtl::Slot> rec("rec");
  source.clk(clk), source.left.bind(left), source.right.bind(right), source.width(fw), source.height(fh);
  fc.clk(clk), fc.reset(reset), fc.left.bind(left), fc.right.bind(right), fc.cfg_width(fw), fc.cfg_height(fh),
      fc.slot(slot), fc.credit_return(credit), fc.output_overflow(overflow), fc.upstream_error(upstream),
      fc.status_error(error), fc.status_code(code);
  rec.clk(clk), rec.in(slot);
  sc_core::sc_start(period() * static_cast<double>(w * h + 40));

  ASSERT_EQ(source.moved.size(), static_cast<std::size_t>(w * h));
  EXPECT_FALSE(error.read()) << "status code " << static_cast<int>(code.read());
  EXPECT_EQ(rtl::FrameController::kLatency, 2);
  for (int k = 0; k < w * h; ++k) {
    const std::size_t e = static_cast<std::size_t>(source.moved[static_cast<std::size_t>(k)]) +
                          rtl::FrameController::kLatency;
    ASSERT_LT(e, rec.recorded.size());
    const rtl::Slot& s = rec.recorded[e];
    EXPECT_TRUE(s.work && s.new_column) << "pixel " << k;
    EXPECT_EQ(s.column, k % w) << "pixel " << k;
    EXPECT_EQ(s.left_px, px[static_cast<std::size_t>(k)]) << "pixel " << k;
    EXPECT_EQ(s.right_px, px[static_cast<std::size_t>(k)]) << "pixel " << k;
  }
  // Every output pixel once, in raster order, with the validity and framing worked out above.
  std::vector<rtl::Slot> emitted;
  for (const rtl::Slot& s : rec.recorded)
    if (s.emit) emitted.push_back(s);
  ASSERT_EQ(emitted.size(), static_cast<std::size_t>(w * h));
  int valid_count = 0;
  for (int j = 0; j < w * h; ++j) {
    const int xc = j % w, yc = j / w;
    const bool expect_valid = yc >= 1 && yc < 4 && xc >= 4 && xc < 8;
    const rtl::Slot& s = emitted[static_cast<std::size_t>(j)];
    EXPECT_EQ(!s.out_invalid && s.emit_from_work, expect_valid) << "output (" << xc << ", " << yc << ")";
    EXPECT_EQ(s.out_sop, j == 0);
    EXPECT_EQ(s.out_eop, j == w * h - 1);
    valid_count += expect_valid ? 1 : 0;
  }
  EXPECT_EQ(valid_count, 12);
  // The first output leaves with pixel r W + r = 10's slot.
  EXPECT_EQ(emitted[0], rec.recorded[static_cast<std::size_t>(source.moved[10]) + rtl::FrameController::kLatency]);
}

TEST(BlockLatency, PrefilterXSobel) {
  // A horizontal ramp 2x (plus 5 per row) on 24 x 6, cap 31: the Sobel-x sum is 2 x (1 + 2 + 1) x 2 = 16 in every interior column,
  // so out = 16 + 31 = 47; columns 0 and W - 1 are cap = 31 (rows reflect, so every row is the same). Output k
  // leaves kLatency = 2 cycles after input k + W + 1 (its window's lower right corner) is accepted.
  const int w = 24, h = 6;  // the narrowest frame at w = 5, D = 16 is 21 wide
  stereo::PipelineConfig config = testcfg::pipeline(5, 16, 16, 32);
  config.mode = stereo::Mode::kOpenCvBm;
  std::vector<std::uint8_t> px;
  for (int k = 0; k < w * h; ++k) px.push_back(static_cast<std::uint8_t>(2 * (k % w) + 5 * (k / w)));
  sc_core::sc_clock clk("clk", period());
  sc_core::sc_signal<bool> reset("reset"), error("error");
  rtl::StreamWires<std::uint8_t> in("in_"), unused("unused_"), out("out_");
  sc_core::sc_signal<std::uint16_t> fw("fw"), fh("fh"), ow("ow"), oh("oh");
  FrameSource source("source", w, h, px);
  rtl::PrefilterXSobel pre("pre", config);
  harness::Recorder<bool> rv("rv");
  harness::Recorder<std::uint8_t> rd("rd");
  harness::Recorder<bool> rs("rs"), re("re");
  // The source's right stream goes nowhere: its ready held high.
  source.clk(clk), source.left.bind(in), source.right.bind(unused), source.width(fw), source.height(fh);
  pre.clk(clk), pre.reset(reset), pre.in.bind(in), pre.in_cfg_width(fw), pre.in_cfg_height(fh), pre.out.bind(out),
      pre.out_cfg_width(ow), pre.out_cfg_height(oh), pre.status_error(error);
  rv.clk(clk), rv.in(out.valid), rd.clk(clk), rd.in(out.data), rs.clk(clk), rs.in(out.sop), re.clk(clk), re.in(out.eop);
  unused.ready.write(true);
  out.ready.write(true);
  sc_core::sc_start(period() * static_cast<double>(w * h + 40));

  ASSERT_EQ(source.moved.size(), static_cast<std::size_t>(w * h));
  EXPECT_FALSE(error.read());
  std::vector<std::size_t> out_edges;
  std::vector<int> values;
  for (std::size_t e = 0; e < rv.recorded.size(); ++e)
    if (rv.recorded[e]) {
      out_edges.push_back(e);
      values.push_back(rd.recorded[e]);
      EXPECT_EQ(rs.recorded[e], out_edges.size() == 1);
      EXPECT_EQ(re.recorded[e], out_edges.size() == static_cast<std::size_t>(w * h));
    }
  ASSERT_EQ(out_edges.size(), static_cast<std::size_t>(w * h));
  EXPECT_EQ(rtl::PrefilterXSobel::kLatency, 2);
  for (int k = 0; k + w + 1 < w * h; ++k)
    EXPECT_EQ(static_cast<long long>(out_edges[static_cast<std::size_t>(k)]) -
                  source.moved[static_cast<std::size_t>(k + w + 1)],
              rtl::PrefilterXSobel::kLatency)
        << "output " << k;
  for (int k = 0; k < w * h; ++k) {
    const int x = k % w;
    EXPECT_EQ(values[static_cast<std::size_t>(k)], x == 0 || x == w - 1 ? 31 : 47) << "output " << k;
  }
}

}  // namespace
