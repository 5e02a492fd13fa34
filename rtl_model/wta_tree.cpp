#include "wta_tree.hpp"

#include <algorithm>

namespace rtl {

Candidate wtaReduce(const Candidate* c, int n) {
  if (n == 1) return c[0];
  const int half = n / 2;
  return wtaNode(wtaReduce(c, half), wtaReduce(c + half, n - half));
}

WtaTree::WtaTree(sc_core::sc_module_name name, const stereo::PipelineConfig& config)
    : sc_module(name),
      parallel_units_(config.parallel_units),
      levels_(config.wtaLevels()),
      level_(static_cast<std::size_t>(levels_)),
      level_slot_(static_cast<std::size_t>(levels_)),
      leaves_(static_cast<std::size_t>(config.parallel_units)),
      config_(config) {
  std::size_t n = leaves_.size();
  for (auto& level : level_) {
    n = (n + 1) / 2;
    level.resize(n);
  }
  SC_HAS_PROCESS(WtaTree);
  SC_METHOD(tick);
  sensitive << clk.pos();
  dont_initialize();
}

int WtaTree::comparatorNodes() const {
  int nodes = 0;
  std::size_t n = leaves_.size();
  while (n > 1) {
    nodes += static_cast<int>(n / 2);
    n = (n + 1) / 2;
  }
  return nodes + 1;  // + the running-winner comparator
}

Resources WtaTree::estimate() const {
  const int cost_bits = config_.costBits();
  const int index_bits = config_.wtaLevels();  // a candidate's index within the group
  const int control_bits = cost::slotControlBits(config_);
  Resources r;
  // A candidate of level l carries its cost and the l low bits of its index: the leaves' indices are constants,
  // and each compare node adds one varying bit, its comparator's answer (registered in the comparator's last
  // LE). So a node of level l is a comparator of costs plus a registered 2:1 mux of the cost and the l - 1
  // varying index bits from below; an odd candidate passes through in registers; each level carries the slot's
  // control bits.
  int level = 0;
  for (std::size_t n = leaves_.size(); n > 1; n = (n + 1) / 2) {
    ++level;
    const int below = std::min(level - 1, index_bits);
    r += (cost::comparator(cost_bits, true) + cost::mux(2, cost_bits + below, true)) * static_cast<long long>(n / 2);
    if (n % 2 != 0) r += cost::registerBits(cost_bits + below);
    r += cost::registerBits(control_bits);
  }
  // Running winner: the cost and the disparity g P + index, loaded (clock enable) with the slot's control bits.
  // With one group it just loads the root; with several a comparator decides, its enable also loads group 0
  // (one LUT), and the group's offset g P joins the root's index: wires when P is a power of two, an adder
  // otherwise.
  r += cost::registerBits(control_bits + cost_bits + config_.disparityBits());
  if (config_.sweeps() > 1) {
    r += cost::comparator(cost_bits) + cost::glue(1);
    const bool power_of_two = (parallel_units_ & (parallel_units_ - 1)) == 0;
    if (!power_of_two) r += cost::adder(config_.disparityBits(), false);
  }
  return r;
}

void WtaTree::trace(sc_core::sc_trace_file* tf) const {
  const std::string p = name();
  sc_core::sc_trace(tf, out_.disparity, p + ".running_disparity");
  sc_core::sc_trace(tf, out_.cost, p + ".running_cost");
}

void WtaTree::tick() {
  if (reset.read()) {
    for (Slot& s : level_slot_) s = Slot{};
    out_ = WinnerBeat{};
    winner.write(out_);
    return;
  }
  const CostBeat& in = costs.read();
  const int base = in.slot.group * parallel_units_;
  // The tree's root: the last level's register, or the input itself for a single unit.
  const Candidate root =
      levels_ > 0 ? wtaCandidate(level_.back()[0]) : Candidate{in.cost[0], static_cast<std::uint16_t>(base)};
  const Slot& root_slot = levels_ > 0 ? level_slot_.back() : in.slot;
  // Running-winner register: a pixel's first group loads it, later groups (higher disparities) compete.
  if (root_slot.work) {
    const Candidate running{out_.cost, out_.disparity};
    const Candidate best = root_slot.group == 0 ? root : wtaNode(running, root);
    out_.cost = best.cost;
    out_.disparity = best.disparity;
  }
  out_.slot = root_slot;
  // Tree levels, last first so each reads its predecessor's value from before this edge.
  for (int l = levels_ - 1; l >= 1; --l) {
    const std::vector<std::uint64_t>& below = level_[static_cast<std::size_t>(l - 1)];
    wtaReduceKeys(below.data(), static_cast<int>(below.size()), level_[static_cast<std::size_t>(l)].data());
    level_slot_[static_cast<std::size_t>(l)] = level_slot_[static_cast<std::size_t>(l - 1)];
  }
  if (levels_ > 0) {
    // Idle slots leave the tree's registers as they are (no toggling, and no work in the simulation).
    if (in.slot.work) {
      const std::uint32_t* cost = in.cost.data();
      for (std::size_t u = 0; u < leaves_.size(); ++u) leaves_[u] = wtaKey(cost[u], base + static_cast<int>(u));
      wtaReduceKeys(leaves_.data(), static_cast<int>(leaves_.size()), level_[0].data());
    }
    level_slot_[0] = in.slot;
  }
  winner.write(out_);
}

}  // namespace rtl
