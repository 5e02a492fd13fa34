// BmLrCheck alone (the OpenCV mode's disp12MaxDiff): a stream worked out by hand, fed to three instances at once
// (N = 0, 1, 2), with idle slots between positions; the vote rule (strict-less cost, first vote kept on ties),
// the two-column check, a column nobody voted for, the D - 1 pixels of lag and the 3-cycle latency.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <vector>

#include "../support/pipeline_config.hpp"
#include "block_harness.hpp"
#include "bm_lr_check.hpp"
#include "stereo/errors.hpp"

namespace {

using harness::period;

stereo::PipelineConfig checkConfig(int max_diff) {
  stereo::PipelineConfig c = testcfg::pipeline(5, 16, 16, 64);
  c.mode = stereo::Mode::kOpenCvBm;
  c.bm.disp12_max_diff = max_diff;
  return c;
}

TEST(BmLrCheck, DecisionAgainstTwoColumns) {
  // Tolerance 16 N in 1/16 px; both columns must disagree; a column without a vote never disagrees.
  EXPECT_FALSE(rtl::BmLrCheck::rejects(80, true, 96, true, 96, 1));   // |16| <= 16
  EXPECT_TRUE(rtl::BmLrCheck::rejects(80, true, 97, true, 97, 1));    // 17 > 16
  EXPECT_TRUE(rtl::BmLrCheck::rejects(80, true, 96, true, 96, 0));
  EXPECT_FALSE(rtl::BmLrCheck::rejects(80, true, 200, true, 80, 0));  // the second column agrees
  EXPECT_FALSE(rtl::BmLrCheck::rejects(80, false, 0, true, 200, 0));  // the first has no vote
  EXPECT_FALSE(rtl::BmLrCheck::rejects(80, true, 200, false, 0, 0));
  EXPECT_EQ(rtl::BmLrCheck::voteOffset(88), 6);   // 5.5 px rounds up
  EXPECT_EQ(rtl::BmLrCheck::voteOffset(87), 5);
  EXPECT_THROW(rtl::BmLrCheck("off", checkConfig(-1)), stereo::ConfigError);
}

TEST(BmLrCheck, HandWorkedVotesTiesAndLatency) {
  // D = 16: position s votes for s - ((v + 8) >> 4) and is checked at s - (v >> 4) and s - ((v + 15) >> 4).
  //   A 20: v 80 cost 100 -> column 15.  B 21: v 96 cost 100 -> 15, a tie: A's vote stays (first kept).
  //     A reads 15 = A: kept. B reads 15 = 80, |96 - 80| = 16: rejected for N = 0 only.
  //   C 30: v 88 (5.5 px) cost 10 -> 24; reads 25 and 24.  D 31: v 100 cost 5 -> 25; reads 25 and 24.
  //     25 = D (100), 24 = C (88): each finds its own vote: both kept.
  //   E 35: v 120 cost 20 -> 27; reads 28 and 27.  F 40: v 200 cost 30 -> 27, costlier than E: E stays.
  //     E kept (27 = E). F reads 28 (nobody voted: never disagrees) and 27 (120, 80 off): kept.
  //   I 49: v 16 cost 1 -> 48.  H 50: v 40 cost 1000 -> 47.  J 51: v 64 cost 1 -> 47, cheaper: J replaces H.
  //     H reads 48 = 16 and 47 = 64, both 24 off: rejected for N = 0 and 1 (tolerance 0, 16), kept for N = 2.
  struct Pixel {
    int position;
    std::uint16_t code;
    std::uint32_t cost;
  };
  const std::vector<Pixel> pixels{{20, 80, 100}, {21, 96, 100}, {30, 88, 10},  {31, 100, 5}, {35, 120, 20},
                                  {40, 200, 30}, {49, 16, 1},   {50, 40, 1000}, {51, 64, 1}};
  const std::map<int, std::set<int>> rejected{{0, {21, 50}}, {1, {50}}, {2, {}}};
  const int positions = 70, d = 16;
  std::map<int, Pixel> at;
  for (const Pixel& p : pixels) at[p.position] = p;

  std::vector<rtl::WinnerBeat> script;
  std::map<int, std::size_t> index_of;  // position -> script index
  for (int s = 0; s < positions; ++s) {
    rtl::WinnerBeat b;
    b.slot.work = b.slot.new_column = b.slot.emit = b.slot.emit_from_work = true;
    b.slot.column = static_cast<std::uint16_t>(s);
    if (at.count(s)) {
      b.slot.pixel_valid = true;
      b.disparity = at[s].code;
      b.cost = at[s].cost;
    }
    index_of[s] = script.size();
    script.push_back(b);
    if (s % 3 == 2) script.emplace_back();  // an idle slot: no position
  }
  sc_core::sc_clock clk("clk", period());
  sc_core::sc_signal<bool> reset("reset");
  sc_core::sc_signal<rtl::WinnerBeat> in("in");
  harness::Driver<rtl::WinnerBeat> driver("driver", script);
  driver.clk(clk), driver.out(in);
  std::vector<std::unique_ptr<rtl::BmLrCheck>> checks;
  std::vector<std::unique_ptr<sc_core::sc_signal<rtl::WinnerBeat>>> outs;
  std::vector<std::unique_ptr<harness::Recorder<rtl::WinnerBeat>>> recs;
  for (int n = 0; n <= 2; ++n) {
    const std::string tag = std::to_string(n);
    checks.push_back(std::make_unique<rtl::BmLrCheck>(("check" + tag).c_str(), checkConfig(n)));
    outs.push_back(std::make_unique<sc_core::sc_signal<rtl::WinnerBeat>>(("out" + tag).c_str()));
    recs.push_back(std::make_unique<harness::Recorder<rtl::WinnerBeat>>(("rec" + tag).c_str()));
    rtl::BmLrCheck& check = *checks.back();
    check.clk(clk), check.reset(reset), check.coded(in), check.checked(*outs.back());
    recs.back()->clk(clk), recs.back()->in(*outs.back());
  }
  sc_core::sc_start(period() * static_cast<double>(script.size() + 8));

  EXPECT_EQ(rtl::BmLrCheck::kLatency, 3);
  for (int n = 0; n <= 2; ++n) {
    const std::vector<rtl::WinnerBeat>& rec = recs[static_cast<std::size_t>(n)]->recorded;
    int checked_valid = 0;
    for (int s = d - 1; s < positions; ++s) {
      // The beat of position s leaves kLatency cycles after it entered and carries pixel p = s - (D - 1).
      const std::size_t out_index = index_of[s] + 1 + rtl::BmLrCheck::kLatency;
      ASSERT_LT(out_index, rec.size());
      const rtl::WinnerBeat& b = rec[out_index];
      ASSERT_EQ(b.slot.column, s) << "N " << n << ": position " << s << " not at latency " << rtl::BmLrCheck::kLatency;
      const int p = s - (d - 1);
      const bool valid = at.count(p) && !rejected.at(n).count(p);
      EXPECT_EQ(b.slot.pixel_valid, valid) << "N " << n << ", pixel " << p;
      if (at.count(p)) {
        EXPECT_EQ(b.disparity, at[p].code) << "N " << n << ", pixel " << p;
      }
      checked_valid += valid;
    }
    EXPECT_EQ(checked_valid, static_cast<int>(pixels.size() - rejected.at(n).size())) << "N " << n;
    EXPECT_EQ(checks[static_cast<std::size_t>(n)]->rejected(), static_cast<long long>(rejected.at(n).size()));
  }
}

}  // namespace
