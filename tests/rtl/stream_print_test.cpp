// How the pipeline's beats print (GoogleTest shows a failing comparison's values this way): every field the
// text names is there, with its value.
#include <gtest/gtest.h>

#include <sstream>

#include "stream.hpp"

namespace {

template <typename T>
std::string text(const T& v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

TEST(StreamPrint, EveryBeatPrintsItsSlotAndFields) {
  rtl::Slot s;
  s.work = s.new_column = true;
  s.column = 7;
  s.group = 2;
  s.emit = true;
  s.out_invalid = false;
  const std::string slot = "{work=1 new=1 x=7 g=2 emit=1 inv=0}";
  EXPECT_EQ(text(s), slot);
  EXPECT_EQ(text(rtl::ColumnBeat{s, {}}), slot);
  EXPECT_EQ(text(rtl::CostBeat{s, {1, 2, 3}}), slot + " costs=3");
  EXPECT_EQ(text(rtl::WinnerBeat{s, 5, 42}), slot + " d=5 cost=42");
  EXPECT_EQ(text(rtl::TextureBeat{s, 99}), slot + " texture=99");
  EXPECT_EQ(text(rtl::PixelCostsBeat{s, {4, 5}, 12}), slot + " costs=2 texture=12");
  EXPECT_EQ(text(rtl::CheckedBeat{s, 3, 10, 11, 12}), slot + " d=3 best=10");
  EXPECT_EQ(text(rtl::CensusBeat{s, {0x1f, 0xa}}), slot + " census=a:1f");
  EXPECT_EQ(text(rtl::CensusColumnBeat{s, {}}), slot);
}

}  // namespace
