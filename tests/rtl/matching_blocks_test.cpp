// The blocks of the census cost, the left-right check and the median, each alone through its ports:
// latency against the header's figure, and every output against a brute-force reference written here from the
// definitions (stereo/sad_config.hpp), not from the blocks' code. One simulation per test process.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <random>
#include <set>
#include <vector>

#include "../support/pipeline_config.hpp"
#include "block_harness.hpp"
#include "census_transform.hpp"
#include "hole_fill.hpp"
#include "lr_check.hpp"
#include "median_filter.hpp"
#include "sad_array.hpp"
#include "wta_tree.hpp"

namespace {

using harness::period;

rtl::Slot pixelSlot(int column, int group, int groups) {
  rtl::Slot s;
  s.work = true;
  s.new_column = group == 0;
  s.column = static_cast<std::uint16_t>(column);
  s.group = static_cast<std::uint16_t>(group);
  (void)groups;
  return s;
}

// Where a slot with this column, group and work flag comes out (recorded index - (script index + 1)); -1: never.
template <typename Out>
std::set<long long> delays(const std::vector<rtl::Slot>& in, const std::vector<Out>& out) {
  std::set<long long> found_delays;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (!in[i].work) continue;
    long long found = -1;
    for (std::size_t j = i + 1; j < out.size() && found < 0; ++j)
      if (out[j].slot.work && out[j].slot.column == in[i].column && out[j].slot.group == in[i].group &&
          out[j].slot.new_column == in[i].new_column)
        found = static_cast<long long>(j) - static_cast<long long>(i + 1);
    found_delays.insert(found);
  }
  return found_delays;
}

// The census vector of (x, y) from the definition: bit k = the k-th neighbour (raster order, centre skipped) is
// strictly darker than the centre.
rtl::CensusVector censusOf(const std::vector<std::vector<int>>& img, int x, int y, int c) {
  const int k = c / 2;
  rtl::CensusVector v;
  int bit = 0;
  for (int dy = -k; dy <= k; ++dy)
    for (int dx = -k; dx <= k; ++dx) {
      if (dx == 0 && dy == 0) continue;
      if (img[static_cast<std::size_t>(y + dy)][static_cast<std::size_t>(x + dx)] <
          img[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)]) {
        if (bit < 64)
          v.lo |= std::uint64_t{1} << bit;
        else
          v.hi |= std::uint64_t{1} << (bit - 64);
      }
      ++bit;
    }
  return v;
}

// One CensusTransform of window c (one per test process: SystemC elaborates once): latency and every vector whose
// window lies inside the image, against a direct census of the frame.
void checkCensusTransform(const int c) {
  {
    const int width = 15, height = 11;
    const stereo::PipelineConfig config = testcfg::pipeline(3, 4, 4, 32);
    std::mt19937 rng(7);
    std::vector<std::vector<int>> img(height, std::vector<int>(width));
    for (auto& row : img)
      for (int& v : row) v = static_cast<int>(rng() % 6);  // few grey levels: many equal neighbours (not darker)
    std::vector<rtl::Slot> slots;
    std::vector<std::pair<int, int>> where;  // pixel of each slot (-1: idle)
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        rtl::Slot s = pixelSlot(x, 0, 1);
        s.left_px = static_cast<std::uint8_t>(img[y][x]);
        s.right_px = 0;
        slots.push_back(s);
        where.emplace_back(x, y);
        if ((x + y) % 7 == 3) {
          slots.emplace_back();  // an idle slot: the vector holds
          where.emplace_back(-1, -1);
        }
      }
    sc_core::sc_clock clk("clk", period());
    sc_core::sc_signal<bool> reset("reset");
    sc_core::sc_signal<rtl::Slot> in("in");
    sc_core::sc_signal<rtl::CensusBeat> out("out");
    harness::Driver<rtl::Slot> drv("drv", slots);
    rtl::CensusTransform ct("ct", config, c, rtl::Image::kLeft);
    harness::Recorder<rtl::CensusBeat> rec("rec");
    drv.clk(clk), drv.out(in);
    ct.clk(clk), ct.reset(reset), ct.slot_in(in), ct.census(out);
    rec.clk(clk), rec.in(out);
    sc_core::sc_start(period() * static_cast<double>(slots.size() + 10));

    EXPECT_EQ(rtl::CensusTransform::kLatency, 3);
    EXPECT_EQ(delays(slots, rec.recorded), std::set<long long>{rtl::CensusTransform::kLatency});
    const int k = c / 2;
    int checked = 0;
    for (std::size_t i = 0; i < slots.size(); ++i) {
      const auto [x, y] = where[i];
      if (x < c - 1 || y < c - 1) continue;  // the window is not all inside the image
      const rtl::CensusBeat& b = rec.recorded[i + 1 + rtl::CensusTransform::kLatency];
      ASSERT_EQ(b.slot, slots[i]);
      EXPECT_EQ(b.vector, censusOf(img, x - k, y - k, c)) << "centre (" << x - k << ", " << y - k << ")";
      ++checked;
    }
    EXPECT_EQ(checked, (width - c + 1) * (height - c + 1));
    // Cost statement: M4K of max_width x (c - 1) x 8 bits, c^2 - 1 comparators.
    EXPECT_EQ(ct.footprint().bits, 32LL * (c - 1) * 8);
    EXPECT_EQ(ct.vectorBits(), c * c - 1);
  }
}

TEST(MatchingBlocks, CensusTransformLatencyAndVectors) { checkCensusTransform(7); }
// c = 3 and 5 take the packed comparison too (up to 64 window pixels), c = 9 the loop: the bit order must be the
// definition's (a permutation applied to both images alike would leave every Hamming cost, and so the disparity
// map, unchanged).
TEST(MatchingBlocks, CensusTransformVectorsWindowThree) { checkCensusTransform(3); }
TEST(MatchingBlocks, CensusTransformVectorsWindowFive) { checkCensusTransform(5); }
TEST(MatchingBlocks, CensusTransformVectorsWindowNine) { checkCensusTransform(9); }

TEST(MatchingBlocks, HammingLanesOfTheSadArray) {
  // w = 3, D = 6, P = 2 (three groups), census c = 5 (24-bit vectors): random vectors; each window cost must equal
  // the sum over the last w columns and the w rows of popcount(L ^ R(x - d)), three cycles after its slot.
  const int w = 3, d_count = 6, p = 2, groups = 3, pixels = 30;
  const stereo::PipelineConfig config = testcfg::pipeline(w, d_count, p, 64);
  const rtl::MatchingCost cost = rtl::MatchingCost::censusOf(5);
  std::mt19937_64 rng(11);
  std::vector<std::array<rtl::CensusVector, 3>> lcol(pixels), rcol(pixels);
  for (int x = 0; x < pixels; ++x)
    for (int r = 0; r < w; ++r) {
      lcol[x][r].lo = rng() & 0xFFFFFF;
      rcol[x][r].lo = rng() & 0xFFFFFF;
    }
  std::vector<rtl::Slot> slots;
  std::vector<rtl::CensusColumnBeat> left, right;
  for (int x = 0; x < pixels; ++x) {
    for (int g = 0; g < groups; ++g) {
      const rtl::Slot s = pixelSlot(x, g, groups);
      slots.push_back(s);
      rtl::CensusColumnBeat lb, rb;
      lb.slot = rb.slot = s;
      for (int r = 0; r < w; ++r) {
        lb.v[static_cast<std::size_t>(r)] = lcol[x][r];
        rb.v[static_cast<std::size_t>(r)] = rcol[x][r];
      }
      left.push_back(lb);
      right.push_back(rb);
    }
    if (x % 4 == 1) {
      slots.emplace_back();
      left.emplace_back();
      right.emplace_back();
    }
  }
  sc_core::sc_clock clk("clk", period());
  sc_core::sc_signal<bool> reset("reset");
  sc_core::sc_signal<rtl::ColumnBeat> unused_l("unused_l"), unused_r("unused_r");
  sc_core::sc_signal<rtl::CensusColumnBeat> l("l"), r("r");
  sc_core::sc_signal<rtl::CostBeat> costs("costs");
  harness::Driver<rtl::CensusColumnBeat> dl("dl", left), dr("dr", right);
  rtl::SadArray sad("sad", config, cost);
  harness::Recorder<rtl::CostBeat> rec("rec");
  dl.clk(clk), dl.out(l), dr.clk(clk), dr.out(r);
  sad.clk(clk), sad.reset(reset), sad.left_column(unused_l), sad.right_column(unused_r), sad.costs(costs);
  sad.left_census(l), sad.right_census(r);
  rec.clk(clk), rec.in(costs);
  sc_core::sc_start(period() * static_cast<double>(slots.size() + 10));

  EXPECT_EQ(delays(slots, rec.recorded), std::set<long long>{rtl::SadArray::kLatency});
  int checked = 0;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    if (!slots[i].work) continue;
    const int x = slots[i].column;
    if (x < w - 1 + d_count - 1) continue;  // the window and the shift register hold real columns
    const rtl::CostBeat& out = rec.recorded[i + 1 + rtl::SadArray::kLatency];
    ASSERT_EQ(out.slot, slots[i]);
    for (int u = 0; u < p; ++u) {
      const int d = slots[i].group * p + u;
      std::uint32_t expected = 0;
      for (int j = 0; j < w; ++j)
        for (int row = 0; row < w; ++row)
          expected += static_cast<std::uint32_t>(
              __builtin_popcountll(lcol[x - j][row].lo ^ rcol[x - j - d][row].lo));
      EXPECT_EQ(out.cost[static_cast<std::size_t>(u)], expected) << "x " << x << " d " << d;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
  // The Hamming lanes replace the absolute differences in the unit's estimate; the SAD unit's stays as it was.
  const rtl::Resources hamming = sad.units[0].estimate();
  EXPECT_GT(hamming.logic_elements, 0);
  EXPECT_EQ(sad.window.registerBits(), 24LL * w * (d_count + 1));
}

// A cost volume for the LR check: pixels in stream order, each with D costs and a validity.
struct Volume {
  int width, rows, disparities;
  std::vector<std::vector<std::uint32_t>> cost;  // [position][d]
  std::vector<bool> valid;
};

// The definition: dL = winner of the left pixel; dR(xr) = winner over d of cost(xr + d, d) over valid left
// columns of the same row; valid left pixels stay valid when dR(x - dL) exists and |dR - dL| <= N.
std::vector<std::pair<int, bool>> lrReference(const Volume& v, int n, long long* rejected) {
  const int total = v.width * v.rows;
  std::vector<int> dl(total, 0);
  for (int s = 0; s < total; ++s) {
    std::uint32_t best = 0xFFFFFFFFu;
    for (int d = 0; d < v.disparities; ++d)
      if (v.cost[s][d] <= best) best = v.cost[s][d], dl[s] = d;
  }
  std::vector<std::pair<int, bool>> out(total);
  *rejected = 0;
  for (int s = 0; s < total; ++s) {
    const int y = s / v.width, x = s % v.width;
    bool ok = v.valid[s];
    if (ok) {
      const int xr = x - dl[s];
      int dr = -1;
      std::uint32_t best = 0xFFFFFFFFu;
      for (int d = 0; d < v.disparities; ++d) {
        const int xl = xr + d;
        if (xl < 0 || xl >= v.width || !v.valid[y * v.width + xl]) continue;
        if (v.cost[y * v.width + xl][d] <= best) best = v.cost[y * v.width + xl][d], dr = d;
      }
      ok = dr >= 0 && std::abs(dr - dl[s]) <= n;
      if (!ok) ++*rejected;
    }
    out[s] = {dl[s], ok};
  }
  return out;
}

TEST(MatchingBlocks, LrCheckAgainstTheDefinitionWithPLessThanD) {
  // D = 6, P = 2 (three groups), N = 1; three rows of 17 pixels, valid columns [D - 1 + 1, W - 1) = [6, 16);
  // costs 0..3 at random (many ties). The block sits behind a WtaTree, as in StereoTop.
  const int d_count = 6, p = 2, groups = 3, width = 17, rows = 3, n = 1;
  const stereo::PipelineConfig config = testcfg::pipeline(3, d_count, p, 64);
  Volume v{width, rows, d_count, {}, {}};
  std::mt19937 rng(5);
  for (int s = 0; s < width * rows; ++s) {
    std::vector<std::uint32_t> c(d_count);
    for (auto& e : c) e = rng() % 4;
    v.cost.push_back(c);
    const int x = s % width;
    v.valid.push_back(x >= d_count && x < width - 1);
  }
  long long rejected = 0;
  const std::vector<std::pair<int, bool>> expected = lrReference(v, n, &rejected);

  std::vector<rtl::Slot> slots;
  std::vector<rtl::CostBeat> beats;
  for (int s = 0; s < width * rows; ++s) {
    for (int g = 0; g < groups; ++g) {
      rtl::Slot slot = pixelSlot(s % width, g, groups);
      slot.pixel_valid = v.valid[s];
      slot.emit = g == groups - 1;
      slot.emit_from_work = slot.emit;
      rtl::CostBeat b;
      b.slot = slot;
      for (int u = 0; u < p; ++u) b.cost.push_back(v.cost[s][g * p + u]);
      slots.push_back(slot);
      beats.push_back(b);
    }
    if (s % 5 == 2) {
      slots.emplace_back();
      beats.emplace_back();
      beats.back().cost.assign(p, 0);
    }
  }
  for (int f = 0; f < d_count - 1; ++f) {  // the flush: D - 1 positions without work bring the last pixels out
    rtl::Slot slot;
    slot.emit = slot.emit_from_work = true;
    slot.column = static_cast<std::uint16_t>(f);
    rtl::CostBeat b;
    b.slot = slot;
    b.cost.assign(p, 0);
    slots.push_back(slot);
    beats.push_back(b);
  }
  sc_core::sc_clock clk("clk", period());
  sc_core::sc_signal<bool> reset("reset");
  sc_core::sc_signal<rtl::CostBeat> costs("costs");
  sc_core::sc_signal<rtl::WinnerBeat> winner("winner"), checked("checked");
  rtl::CostBeat idle;
  idle.cost.assign(p, 0);
  costs.write(idle);
  harness::Driver<rtl::CostBeat> drv("drv", beats);
  rtl::WtaTree wta("wta", config);
  rtl::LrCheck lr("lr", config, n);
  harness::Recorder<rtl::WinnerBeat> rec("rec");
  drv.clk(clk), drv.out(costs);
  wta.clk(clk), wta.reset(reset), wta.costs(costs), wta.winner(winner);
  lr.clk(clk), lr.reset(reset), lr.costs(costs), lr.winner(winner), lr.checked(checked);
  rec.clk(clk), rec.in(checked);
  sc_core::sc_start(period() * static_cast<double>(slots.size() + 20));

  const long long lat = rtl::WtaTree::latency(config) + rtl::LrCheck::kLatency;
  EXPECT_EQ(rtl::LrCheck::kLatency, 1);
  EXPECT_EQ(delays(slots, rec.recorded), std::set<long long>{lat});
  // Pixel events in order: position e outputs pixel e - (D - 1).
  int event = 0, compared = 0;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    if (!rtl::endsPixel(slots[i], groups)) continue;
    const int pixel = event++ - (d_count - 1);
    if (pixel < 0) continue;
    const rtl::WinnerBeat& out = rec.recorded[i + 1 + static_cast<std::size_t>(lat)];
    EXPECT_EQ(out.slot.pixel_valid, expected[pixel].second) << "pixel " << pixel;
    if (expected[pixel].second) {
      EXPECT_EQ(out.disparity, expected[pixel].first) << "pixel " << pixel;
    }
    ++compared;
  }
  EXPECT_EQ(compared, width * rows);
  EXPECT_EQ(lr.rejected(), rejected);
  EXPECT_GT(rejected, 0);  // the random costs reject some pixels, keep others
  EXPECT_LT(rejected, 30);
}

TEST(MatchingBlocks, MedianNetworkIsAMedianOnEveryBinaryInputAndAtRandom) {
  // 0-1 principle: a comparator network that selects the median of every 0/1 input selects it for all inputs.
  for (int bits = 0; bits < 512; ++bits) {
    std::array<std::uint16_t, 9> v{};
    int ones = 0;
    for (int i = 0; i < 9; ++i) ones += (v[static_cast<std::size_t>(i)] = (bits >> i) & 1);
    EXPECT_EQ(rtl::MedianFilter::median9(v), ones >= 5 ? 1 : 0) << bits;
  }
  std::mt19937 rng(3);
  for (int t = 0; t < 200; ++t) {
    std::array<std::uint16_t, 9> v{};
    for (auto& e : v) e = static_cast<std::uint16_t>(rng() % 8);
    std::array<std::uint16_t, 9> s = v;
    std::sort(s.begin(), s.end());
    EXPECT_EQ(rtl::MedianFilter::median9(v), s[4]);
  }
}

TEST(MatchingBlocks, MedianFilterLatencyAndNeighbourhoods) {
  // A 16 x 9 map in stream order (the pipeline's invariant: columns 0 and W - 1, rows 0 and H - 1 invalid), random
  // disparities 0..7 and holes; then W + 1 flush positions. Position e outputs pixel e - (W + 1).
  const int width = 16, height = 9, groups = 2;
  const stereo::PipelineConfig config = testcfg::pipeline(3, 8, 4, 32);
  std::mt19937 rng(9);
  std::vector<int> disp(width * height);
  std::vector<bool> valid(width * height);
  for (int i = 0; i < width * height; ++i) {
    const int x = i % width, y = i / width;
    disp[i] = static_cast<int>(rng() % 8);
    valid[i] = x > 0 && x < width - 1 && y > 0 && y < height - 1 && rng() % 10 != 0;
  }
  std::vector<rtl::Slot> slots;
  std::vector<rtl::WinnerBeat> beats;
  for (int i = 0; i < width * height + width + 1; ++i) {
    const bool flush = i >= width * height;
    for (int g = 0; g < (flush ? 1 : groups); ++g) {
      rtl::WinnerBeat b;
      if (flush) {
        b.slot.emit = b.slot.emit_from_work = true;
        b.slot.column = static_cast<std::uint16_t>((i - width * height) % width);
      } else {
        b.slot = pixelSlot(i % width, g, groups);
        b.slot.pixel_valid = valid[i];
        b.disparity = static_cast<std::uint16_t>(g == groups - 1 ? disp[i] : 99);  // only the last group counts
      }
      slots.push_back(b.slot);
      beats.push_back(b);
    }
    if (i % 9 == 4) {
      slots.emplace_back();
      beats.emplace_back();
    }
  }
  sc_core::sc_clock clk("clk", period());
  sc_core::sc_signal<bool> reset("reset");
  sc_core::sc_signal<rtl::WinnerBeat> in("in"), out("out");
  harness::Driver<rtl::WinnerBeat> drv("drv", beats);
  rtl::MedianFilter med("med", config);
  harness::Recorder<rtl::WinnerBeat> rec("rec");
  drv.clk(clk), drv.out(in);
  med.clk(clk), med.reset(reset), med.in(in), med.out(out);
  rec.clk(clk), rec.in(out);
  sc_core::sc_start(period() * static_cast<double>(slots.size() + 10));

  EXPECT_EQ(rtl::MedianFilter::kLatency, 4);
  EXPECT_EQ(delays(slots, rec.recorded), std::set<long long>{rtl::MedianFilter::kLatency});
  int event = 0, compared = 0, filtered = 0;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    if (!rtl::endsPixel(slots[i], groups)) continue;
    const int q = event++ - (width + 1);
    if (q < 0) continue;
    const int x = q % width, y = q / width;
    bool all = valid[q];
    std::vector<int> nine;
    for (int dy = -1; dy <= 1 && all; ++dy)
      for (int dx = -1; dx <= 1 && all; ++dx) {
        const int j = (y + dy) * width + x + dx;
        all = all && valid[j];
        nine.push_back(disp[j]);
      }
    int expected = disp[q];
    if (all) {
      std::sort(nine.begin(), nine.end());
      expected = nine[4];
      filtered += expected != disp[q];
    }
    const rtl::WinnerBeat& b = rec.recorded[i + 1 + rtl::MedianFilter::kLatency];
    EXPECT_EQ(b.slot.pixel_valid, valid[q]) << q;
    if (valid[q]) {
      EXPECT_EQ(b.disparity, expected) << "pixel (" << x << ", " << y << ")";
    }
    ++compared;
  }
  EXPECT_EQ(compared, width * height);
  EXPECT_GT(filtered, 3);  // the median changed some pixels
  EXPECT_EQ(med.footprint().bits, 32LL * 2 * (config.disparityBits() + 1));
}

}  // namespace

namespace {

TEST(MatchingBlocks, EstimatesAgainstHandCounts) {
  // Census c = 5 at max_width 32, one group (7 slot control bits), 5 column-address bits:
  //   RAM 32 x 4 x 8 = 1,024 bits (one M4K); the slot's 7 + 5 bits in each of the three stages (36 register LEs);
  //   the pixel (8) and the 25 x 8 window (200); 24 registered 8-bit comparators of 9 LEs each (216, 24
  //   registers). 460 LEs, 268 registers.
  const stereo::PipelineConfig config = testcfg::pipeline(3, 4, 4, 32);
  rtl::CensusTransform ct("ct", config, 5, rtl::Image::kLeft);
  const rtl::Resources c = ct.estimate();
  EXPECT_EQ(c.memory_bits, 1024);
  EXPECT_EQ(c.m4k_blocks, 1);
  EXPECT_EQ(c.logic_elements, 460);
  EXPECT_EQ(c.registers, 268);
  // A Hamming lane of 24 bits: 24 XOR LUTs and a popcount tree of 12 x 2 + 6 x 3 + 3 x 4 + 5 + 5 = 64 adder LEs.
  EXPECT_EQ(rtl::cost::hammingDistance(24).logic_elements, 88);
  // The SAD unit with census lanes (w = 3, c = 5, one group): 3 lanes (264), the 3-input tree of 5-bit counts
  // (6 + 7 = 13), S + C - C' at costBits = bitsFor(9 x 24) = 8 (16), and the history's 21 register-only bits
  // (columnCostBits 7 + 8 + 3 x 7 = 36 register bits less the 15 in adder LEs): 314 LEs.
  stereo::PipelineConfig census = config;
  census.sad.cost = stereo::CostFunction::kCensus;
  census.sad.census_window = 5;
  rtl::SadUnit unit("unit", census, 0);
  EXPECT_EQ(census.costBits(), 8);
  EXPECT_EQ(unit.estimate().logic_elements, 314);
  // With groups the XOR sits behind the G:1 select of the right bits (3 x 24 = 72 of them). Two groups (D = 8):
  // the 2:1 select's LUT takes the left bit too, 72 LUTs and no XOR LUT; the lanes' popcounts (192), the tree
  // (13), the window-sum adders (16), the history of 7 + 2 x (8 + 21) bits less the 15 in adder LEs (50): 343.
  // Four groups (D = 16): the 4:1 select behind the XOR is four LUTs a bit (288); 7 + 4 x 29 - 15 = 108 history
  // bits: 617. Eight (D = 32): the 8:1 select's five LUTs a bit take the XOR (360); 7 + 8 x 29 - 15 = 224: 805.
  stereo::PipelineConfig groups = census;
  groups.sad.disparities = 8;
  EXPECT_EQ(rtl::SadUnit("unit_g2", groups, 0).estimate().logic_elements, 343);
  groups.sad.disparities = 16;
  EXPECT_EQ(rtl::SadUnit("unit_g4", groups, 0).estimate().logic_elements, 617);
  groups.sad.disparities = 32;
  EXPECT_EQ(rtl::SadUnit("unit_g8", groups, 0).estimate().logic_elements, 805);
  // The check and the median hold at least the registers their headers list and grow with D.
  stereo::PipelineConfig small = testcfg::pipeline(3, 8, 4, 32), large = testcfg::pipeline(3, 32, 4, 32);
  rtl::LrCheck lr_small("lr_small", small, 1), lr_large("lr_large", large, 1);
  EXPECT_GE(lr_small.estimate().registers, lr_small.registerBits());
  // The check at w = 3, D = 8, P = 4 (cb 12, db 3, two groups, 8 slot control bits, alignment 3): the running
  // winners 8 x 16 bits, each a 3:1 choice of 2 LUTs (256); 4 comparators of 13 LEs and their candidate LUT (56);
  // 4 group selects of 13 bits (52); F 8 x 4, the left line 7 x 4 and the alignment 3 x 5 register bits (75); the
  // 8:1 select of 4 bits (20), |F - dL| (7), its comparator (4) and the verdict (1); the 32-bit counter; the output
  // register of 3 + 8 + 1 bits. 515 LEs.
  EXPECT_EQ(small.costBits(), 12);
  EXPECT_EQ(lr_small.estimate().logic_elements, 515);
  EXPECT_GT(lr_large.estimate().logic_elements, 3 * lr_small.estimate().logic_elements);
  rtl::MedianFilter med("med", small);
  EXPECT_EQ(med.estimate().memory_bits, 32 * 2 * (small.disparityBits() + 1));
  EXPECT_GT(med.estimate().logic_elements, rtl::MedianFilter::kCompareExchanges * small.disparityBits());
}

}  // namespace

namespace {

TEST(MatchingBlocks, HoleFillLatencyAndRules) {
  // Two 13 x 7 frames in stream order, SAD w 3, D 4: m = 1, x0 = D - 1 + m = 4, V = rows [1, 6) x columns [4, 12).
  // Pixels of V valid with probability 0.7 (random disparities 0..3), every other pixel outside V (out_invalid),
  // one beat per pixel (emit, P = D) with idle cycles between some. The reference below is the definition's loops.
  const int width = 13, height = 7, frames = 2;
  const stereo::PipelineConfig config = testcfg::pipeline(3, 4, 4, 32);
  const int m = config.sad.margin(), x0 = config.sad.firstValidColumn();
  std::mt19937 rng(21);
  std::vector<std::vector<int>> disp(frames, std::vector<int>(width * height)), want = disp;
  std::vector<std::vector<bool>> valid(frames, std::vector<bool>(width * height)), want_valid = valid;
  std::vector<rtl::Slot> slots;
  std::vector<rtl::WinnerBeat> beats;
  for (int f = 0; f < frames; ++f)
    for (int i = 0; i < width * height; ++i) {
      const int x = i % width, y = i / width;
      const bool in_v = y >= m && y < height - m && x >= x0 && x < width - m;
      disp[f][i] = static_cast<int>(rng() % 4);
      valid[f][i] = in_v && rng() % 10 < 7;
      rtl::WinnerBeat b;
      b.slot = pixelSlot(x, 0, 1);
      b.slot.emit = b.slot.emit_from_work = true;
      b.slot.out_invalid = !in_v;
      b.slot.out_sop = i == 0;
      b.slot.pixel_valid = valid[f][i];
      b.disparity = static_cast<std::uint16_t>(disp[f][i]);
      slots.push_back(b.slot);
      beats.push_back(b);
      if (i % 7 == 3) {
        slots.emplace_back();
        beats.emplace_back();
      }
    }
  for (int f = 0; f < frames; ++f) {
    want[f] = disp[f];
    want_valid[f] = valid[f];
    for (int y = m; y < height - m; ++y)
      for (int x = x0 + 1; x < width; ++x)
        if (!want_valid[f][y * width + x] && want_valid[f][y * width + x - 1]) {
          want_valid[f][y * width + x] = true;
          want[f][y * width + x] = want[f][y * width + x - 1];
        }
    for (int y = height - m; y < height; ++y)
      for (int x = x0; x < width; ++x) {
        want_valid[f][y * width + x] = want_valid[f][(y - 1) * width + x];
        want[f][y * width + x] = want[f][(y - 1) * width + x];
      }
  }
  sc_core::sc_clock clk("clk", period());
  sc_core::sc_signal<bool> reset("reset");
  sc_core::sc_signal<rtl::WinnerBeat> in("in"), out("out");
  harness::Driver<rtl::WinnerBeat> drv("drv", beats);
  rtl::HoleFill fill("fill", config);
  harness::Recorder<rtl::WinnerBeat> rec("rec");
  drv.clk(clk), drv.out(in);
  fill.clk(clk), fill.reset(reset), fill.in(in), fill.out(out);
  rec.clk(clk), rec.in(out);
  sc_core::sc_start(period() * static_cast<double>(slots.size() + 10));

  EXPECT_EQ(rtl::HoleFill::kLatency, 2);
  EXPECT_EQ(delays(slots, rec.recorded), std::set<long long>{rtl::HoleFill::kLatency});
  int event = 0, filled = 0;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    if (!slots[i].emit) continue;
    const int f = event / (width * height), q = event % (width * height);
    ++event;
    const rtl::WinnerBeat& b = rec.recorded[i + 1 + rtl::HoleFill::kLatency];
    // What DisparityOutput makes of the beat.
    const bool out_valid = !b.slot.out_invalid && b.slot.emit_from_work && b.slot.pixel_valid;
    EXPECT_EQ(out_valid, want_valid[f][q]) << "frame " << f << " pixel (" << q % width << ", " << q / width << ")";
    if (want_valid[f][q]) {
      EXPECT_EQ(b.disparity, want[f][q]) << "frame " << f << " pixel (" << q % width << ", " << q / width << ")";
    }
    filled += want_valid[f][q] && !valid[f][q];
  }
  EXPECT_EQ(event, frames * width * height);
  EXPECT_GT(filled, 20);
  EXPECT_EQ(fill.filled(), filled);
  EXPECT_EQ(fill.footprint().bits, 32LL * (config.disparityBits() + 1));
}

TEST(MatchingBlocks, HoleFillEstimateByHand) {
  // SAD w 3, D 8, P 8, max_width 32: db 3, 7 slot control bits (one group), 5 column bits, m = 1 (2 counter bits).
  // RAM 32 x 4 = 128 bits (one M4K); stage 1: 7 + 5 + 3 + 1 + 1 = 17 register LEs; the counter 2, its comparator 3
  // LUTs, the frame flag 1, the previous pixel 4; the 3:1 choice of 4 bits, 2 LUTs a bit with its 4 registers (8);
  // the slot 7. 42 LEs, 35 registers.
  const stereo::PipelineConfig config = testcfg::pipeline(3, 8, 8, 32);
  rtl::HoleFill fill("fill", config);
  const rtl::Resources r = fill.estimate();
  EXPECT_EQ(r.memory_bits, 128);
  EXPECT_EQ(r.m4k_blocks, 1);
  EXPECT_EQ(r.logic_elements, 42);
  EXPECT_EQ(r.registers, 35);
}

}  // namespace
