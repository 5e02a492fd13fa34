#include "lr_check.hpp"

#include <cstdlib>

#include "stereo/errors.hpp"
#include "wta_tree.hpp"

namespace rtl {

LrCheck::LrCheck(sc_core::sc_module_name name, const stereo::PipelineConfig& config, int max_difference)
    : ClockedBlock(name, clk),
      config_(config),
      disparities_(config.sad.disparities),
      parallel_units_(config.parallel_units),
      groups_(config.sweeps()),
      max_difference_(max_difference),
      align_(WtaTree::latency(config)),
      running_(static_cast<std::size_t>(config.sad.disparities)),
      align_line_(static_cast<std::size_t>(WtaTree::latency(config))),
      align_event_(static_cast<std::size_t>(WtaTree::latency(config)), false),
      finals_(static_cast<std::size_t>(config.sad.disparities)),
      left_(static_cast<std::size_t>(config.sad.disparities)) {
  if (max_difference < 0) throw stereo::ConfigError("LrCheck: the maximum difference must be >= 0");
}

long long LrCheck::registerBits() const {
  const long long db = config_.disparityBits();
  const long long d = disparities_;
  return d * (config_.aggregatedCostBits() + db + 1) + d * (db + 1) + (d - 1) * (db + 1) + align_ * (db + 2) + 32 +
         (db + cost::slotControlBits(config_) + 1);
}

Resources LrCheck::estimate() const {
  using namespace cost;
  const int cb = config_.aggregatedCostBits();
  const int db = config_.disparityBits();
  const int control = slotControlBits(config_);
  Resources r;
  // The running winners: D entries of cost, index and exists, shifted at a pixel's first slot and loaded from
  // their comparator's candidate when it wins. Each bit is a registered 3:1 choice of the shifted-in neighbour,
  // the entry itself and the candidate: five inputs (those three bits, the shift and the load), more than one
  // 4-input LUT holds, so two LUTs per bit (hdl/lr_check.v's run_d; counted as one, the estimate was 660 LEs
  // against the netlist's 878 at census c 5, w 5, D 16, P 4).
  r += mux(3, (cb + db + 1) * disparities_, true);
  r += (comparator(cb) + glue(1)) * parallel_units_;
  // With D / P groups unit u compares against R[g P + u]: a G:1 select of the entry into the comparator.
  r += mux(groups_, cb + 1, false) * parallel_units_;
  // F: the final right disparities (a shift register), the left winners' delay line, the alignment delay line.
  r += cost::registerBits(static_cast<long long>(disparities_) * (db + 1));
  r += cost::registerBits(static_cast<long long>(disparities_ - 1) * (db + 1));
  r += cost::registerBits(static_cast<long long>(align_) * (db + 2));
  // The check: F[dL] through a D:1 mux, |F[dL] - dL| (a difference and its sign) against N, the valid flag.
  r += mux(disparities_, db + 1, false);
  r += absoluteDifference(db) + comparator(db) + glue(1);
  // The rejection counter and the output register (disparity, slot control bits, pixel_valid).
  r += counter(32);
  r += cost::registerBits(db + control + 1);
  return r;
}

void LrCheck::trace(sc_core::sc_trace_file* tf) const {
  const std::string p = name();
  sc_trace(tf, out_, p + ".checked");
  sc_core::sc_trace(tf, out_.slot.pixel_valid, p + ".pixel_valid");
  sc_core::sc_trace(tf, rejected_, p + ".rejected");
}

void LrCheck::clear() {
  for (Running& e : running_) e = Running{};
  for (Final& f : align_line_) f = Final{};
  std::fill(align_event_.begin(), align_event_.end(), false);
  for (Final& f : finals_) f = Final{};
  for (Left& l : left_) l = Left{};
  running_head_ = align_pos_ = finals_head_ = left_head_ = 0;
  out_ = WinnerBeat{};
}

void LrCheck::tick() {
  if (reset.read()) {
    clear();
    rejected_ = 0;
    checked.write(out_);
    return;
  }
  // Cost side: the diagonal running winners, updated with this slot's costs.
  const CostBeat& c = costs.read();
  Final done;
  const bool cost_event = endsPixel(c.slot, groups_);
  if (startsPixel(c.slot)) {
    running_head_ = running_head_ == 0 ? disparities_ - 1 : running_head_ - 1;
    running(0) = Running{};
  }
  if (c.slot.work && c.slot.pixel_valid) {
    const int first = c.slot.group * parallel_units_;
    for (int u = 0; u < parallel_units_; ++u) {
      Running& e = running(first + u);
      const std::uint32_t cost = c.cost[static_cast<std::size_t>(u)];
      if (!e.exists || cost <= e.cost) e = Running{cost, static_cast<std::uint16_t>(first + u), true};
    }
  }
  if (cost_event) {
    const Running& oldest = running(disparities_ - 1);
    done = Final{oldest.disparity, oldest.exists};
  }
  // The alignment delay line: this slot's final right disparity meets its winner align_ edges later.
  const std::size_t a = static_cast<std::size_t>(align_pos_);
  const Final aligned = align_line_[a];
  const bool aligned_event = align_event_[a];
  align_line_[a] = done;
  align_event_[a] = cost_event;
  align_pos_ = align_pos_ + 1 == align_ ? 0 : align_pos_ + 1;

  // Winner side: the check of the pixel D - 1 positions back.
  const WinnerBeat& w = winner.read();
  out_.slot = w.slot;
  if (endsPixel(w.slot, groups_)) {
    if (!aligned_event) SC_REPORT_ERROR("LrCheck", "costs and winner out of step (a design bug)");
    finals_head_ = finals_head_ == 0 ? disparities_ - 1 : finals_head_ - 1;
    finals_[static_cast<std::size_t>(finals_head_)] = aligned;
    left_head_ = left_head_ == 0 ? disparities_ - 1 : left_head_ - 1;
    left_[static_cast<std::size_t>(left_head_)] = Left{w.disparity, w.slot.work && w.slot.pixel_valid};
    const Left& p = left_[static_cast<std::size_t>((left_head_ + disparities_ - 1) % disparities_)];
    bool valid = p.valid;
    if (valid) {
      const Final& right = finals_[static_cast<std::size_t>((finals_head_ + p.disparity) % disparities_)];
      valid = right.exists && std::abs(static_cast<int>(right.disparity) - static_cast<int>(p.disparity)) <= max_difference_;
      if (!valid) ++rejected_;
    }
    out_.disparity = p.disparity;
    out_.cost = 0;
    out_.slot.pixel_valid = valid;
  }
  checked.write(out_);
}

}  // namespace rtl
