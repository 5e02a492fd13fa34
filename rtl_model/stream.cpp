#include "stream.hpp"

namespace rtl {

std::ostream& operator<<(std::ostream& os, const Slot& s) {
  os << "{work=" << s.work << " new=" << s.new_column << " x=" << s.column << " g=" << s.group
     << " emit=" << s.emit << " inv=" << s.out_invalid;
  if (s.sgm_region != 0u) os << " xc=" << s.sgm_centre << " sgm=0x" << std::hex << s.sgm_region << std::dec;
  return os << "}";
}
std::ostream& operator<<(std::ostream& os, const ColumnBeat& b) { return os << b.slot; }
std::ostream& operator<<(std::ostream& os, const CostBeat& b) { return os << b.slot << " costs=" << b.cost.size(); }
std::ostream& operator<<(std::ostream& os, const WinnerBeat& b) {
  return os << b.slot << " d=" << b.disparity << " cost=" << b.cost;
}

std::ostream& operator<<(std::ostream& os, const CensusBeat& b) {
  return os << b.slot << " census=" << std::hex << b.vector.hi << ":" << b.vector.lo << std::dec;
}
std::ostream& operator<<(std::ostream& os, const CensusColumnBeat& b) { return os << b.slot; }

std::ostream& operator<<(std::ostream& os, const TextureBeat& b) { return os << b.slot << " texture=" << b.texture; }
std::ostream& operator<<(std::ostream& os, const PixelCostsBeat& b) {
  return os << b.slot << " costs=" << b.cost.size() << " texture=" << b.texture;
}
std::ostream& operator<<(std::ostream& os, const CheckedBeat& b) {
  return os << b.slot << " d=" << b.disparity << " best=" << b.best;
}

void sc_trace(sc_core::sc_trace_file* tf, const Slot& s, const std::string& name) {
  sc_core::sc_trace(tf, s.work, name + ".work");
  sc_core::sc_trace(tf, s.new_column, name + ".new_column");
  sc_core::sc_trace(tf, s.column, name + ".column");
  sc_core::sc_trace(tf, s.group, name + ".group");
  sc_core::sc_trace(tf, s.emit, name + ".emit");
  sc_core::sc_trace(tf, s.out_invalid, name + ".out_invalid");
  sc_core::sc_trace(tf, s.sgm_centre, name + ".sgm_centre");
  sc_core::sc_trace(tf, s.sgm_region, name + ".sgm_region");
}
void sc_trace(sc_core::sc_trace_file* tf, const ColumnBeat& b, const std::string& name) {
  sc_trace(tf, b.slot, name + ".slot");
}
void sc_trace(sc_core::sc_trace_file* tf, const CostBeat& b, const std::string& name) {
  sc_trace(tf, b.slot, name + ".slot");
}
void sc_trace(sc_core::sc_trace_file* tf, const WinnerBeat& b, const std::string& name) {
  sc_trace(tf, b.slot, name + ".slot");
  sc_core::sc_trace(tf, b.disparity, name + ".disparity");
  sc_core::sc_trace(tf, b.cost, name + ".cost");
}

}  // namespace rtl

namespace rtl {

void sc_trace(sc_core::sc_trace_file* tf, const TextureBeat& b, const std::string& name) {
  sc_trace(tf, b.slot, name + ".slot");
  sc_core::sc_trace(tf, b.texture, name + ".texture");
}
void sc_trace(sc_core::sc_trace_file* tf, const PixelCostsBeat& b, const std::string& name) {
  sc_trace(tf, b.slot, name + ".slot");
  sc_core::sc_trace(tf, b.texture, name + ".texture");
}
void sc_trace(sc_core::sc_trace_file* tf, const CheckedBeat& b, const std::string& name) {
  sc_trace(tf, b.slot, name + ".slot");
  sc_core::sc_trace(tf, b.disparity, name + ".disparity");
  sc_core::sc_trace(tf, b.best, name + ".best");
}

}  // namespace rtl

namespace rtl {

void sc_trace(sc_core::sc_trace_file* tf, const CensusBeat& b, const std::string& name) {
  sc_trace(tf, b.slot, name + ".slot");
  sc_core::sc_trace(tf, b.vector.lo, name + ".census_lo");
  sc_core::sc_trace(tf, b.vector.hi, name + ".census_hi");
}
void sc_trace(sc_core::sc_trace_file* tf, const CensusColumnBeat& b, const std::string& name) {
  sc_trace(tf, b.slot, name + ".slot");
}

}  // namespace rtl
