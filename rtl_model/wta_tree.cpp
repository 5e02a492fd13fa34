#include "wta_tree.hpp"

#include <algorithm>

#include "stereo/errors.hpp"

namespace rtl {

Candidate wtaReduce(const Candidate* c, int n) {
  if (n == 1) return c[0];
  const int half = n / 2;
  return wtaNode(wtaReduce(c, half), wtaReduce(c + half, n - half));
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
[[gnu::target_clones("avx2", "default")]]
#endif
std::uint64_t wtaMinKey(const std::uint32_t* cost, int n, int first) {
  std::int32_t best = std::numeric_limits<std::int32_t>::max();
  for (int u = 0; u < n; ++u) {
    const auto key = static_cast<std::int32_t>((cost[u] << 8) | static_cast<std::uint32_t>(255 - u));
    best = key < best ? key : best;
  }
  const auto b = static_cast<std::uint32_t>(best);
  return wtaKey(b >> 8, first + 255 - static_cast<int>(b & 0xFF));
}

WtaTree::WtaTree(sc_core::sc_module_name name, const stereo::PipelineConfig& config)
    : ClockedBlock(name, clk),
      parallel_units_(config.parallel_units),
      levels_(config.wtaLevels()),
      level_key_(static_cast<std::size_t>(levels_), 0),
      level_slot_(static_cast<std::size_t>(levels_)),
      leaves_(static_cast<std::size_t>(config.parallel_units)),
      config_(config) {
  // wtaMinKey's 32-bit keys (stereo::Limits keeps both far inside).
  if (config.parallel_units > 256 || config.aggregatedCostBits() > 23)
    throw stereo::ConfigError("WtaTree: at most 256 units and 23-bit costs");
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
  const int cost_bits = config_.aggregatedCostBits();  // the window costs, or with SGM the path sums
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
  const std::size_t head = static_cast<std::size_t>(head_);
  const Candidate root =
      levels_ > 0 ? wtaCandidate(level_key_[head]) : Candidate{in.cost[0], static_cast<std::uint16_t>(base)};
  const Slot root_slot = levels_ > 0 ? level_slot_[head] : in.slot;
  // Running-winner register: a pixel's first group loads it, later groups (higher disparities) compete.
  if (root_slot.work) {
    const Candidate running{out_.cost, out_.disparity};
    const Candidate best = root_slot.group == 0 ? root : wtaNode(running, root);
    out_.cost = best.cost;
    out_.disparity = best.disparity;
  }
  out_.slot = root_slot;
  if (levels_ > 0) {
    // The slot enters the tree; idle slots leave the key registers as they are (no toggling, no work).
    if (in.slot.work) level_key_[head] = wtaMinKey(in.cost.data(), parallel_units_, base);
    level_slot_[head] = in.slot;
    head_ = head_ + 1 == levels_ ? 0 : head_ + 1;
  }
  winner.write(out_);
}

}  // namespace rtl
