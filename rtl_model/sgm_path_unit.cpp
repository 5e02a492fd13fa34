#include "sgm_path_unit.hpp"

#include <algorithm>
#include <cstring>

namespace rtl {

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
[[gnu::target_clones("avx2", "default")]]
#endif
std::uint32_t sgmPathCells(const std::uint32_t* cost, const std::uint32_t* prev, std::uint32_t prev_min,
                           std::uint32_t p1, std::uint32_t p2, int n, std::uint32_t* out) {
  const std::uint32_t jump = prev_min + p2;
  std::uint32_t smallest = kSgmFar;
  for (int d = 0; d < n; ++d) {
    const std::uint32_t lower = prev[d - 1] + p1, higher = prev[d + 1] + p1;
    std::uint32_t m = std::min(prev[d], jump);
    m = std::min(m, std::min(lower, higher));
    const std::uint32_t l = cost[d] + (m - prev_min);
    out[d] = l;
    smallest = std::min(smallest, l);
  }
  return smallest;
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
[[gnu::target_clones("avx2", "default")]]
#endif
std::uint32_t sgmMinimum(const std::uint32_t* v, int n) {
  std::uint32_t m = v[0];
  for (int d = 1; d < n; ++d) m = std::min(m, v[d]);
  return m;
}

SgmPathUnit::SgmPathUnit(const stereo::PipelineConfig& config, int path)
    : config_(config),
      path_(path),
      disparities_(config.sad.disparities),
      path_bits_(config.sgmPathBits()),
      p1_(static_cast<std::uint32_t>(config.sad.sgm_p1)),
      p2_(static_cast<std::uint32_t>(config.sad.sgm_p2)),
      m_register_(stereo::sgm_path::kDy[path] == 0 && config.sweeps() >= 2),
      word_offset_(1 - stereo::sgm_path::kDx[path]),
      l_(static_cast<std::size_t>(config.sad.disparities) + 3, kSgmFar) {
  const std::size_t word = static_cast<std::size_t>(disparities_) + 3;
  if (!rowPath()) {
    store_.assign(word, kSgmFar);
    return;
  }
  ram_ = std::make_unique<M4kRam>(config.max_width, static_cast<int>(word * sizeof(std::uint32_t)));
  words_.assign(static_cast<std::size_t>(word_offset_) + 1, std::vector<std::uint32_t>(word, kSgmFar));
}

void SgmPathUnit::clear() {
  std::fill(l_.begin() + 1, l_.begin() + 1 + disparities_, 0u);
  l_[static_cast<std::size_t>(disparities_) + 2] = 0;
  l_min_ = 0;
  m_ = 0;
  for (auto& w : words_) std::fill(w.begin(), w.end(), kSgmFar);
  words_head_ = 0;
}

void SgmPathUnit::readAhead(int address) {
  if (ram_) ram_->read(address);
}

void SgmPathUnit::loadPath(const std::uint32_t* cost, bool q_in) {
  const std::uint32_t* prev = nullptr;
  std::uint32_t prev_min = 0;
  if (ram_) {
    // The RAM's output (column xc + 1) enters the ring; the word this path takes is word_offset_ pixels old.
    std::vector<std::uint32_t>& head = words_[static_cast<std::size_t>(words_head_)];
    std::memcpy(head.data(), ram_->q(), head.size() * sizeof(std::uint32_t));
    words_head_ = words_head_ == word_offset_ ? 0 : words_head_ + 1;
    const std::vector<std::uint32_t>& w = words_[static_cast<std::size_t>(words_head_)];
    prev = w.data() + 1;
    prev_min = w[static_cast<std::size_t>(disparities_) + 2];
  } else {
    // The cells read L_r(q) and write L_r(p): for the L path both are the L register (its old value), so the
    // cells write the other of two buffers (the hardware's register reads before it loads). The min tree's
    // output is the old L's minimum, computed when the old L was.
    l_.swap(store_);
    prev = store_.data() + 1;
    prev_min = m_register_ ? m_ : l_min_;
  }
  std::uint32_t* out = l_.data() + 1;
  if (!q_in) {
    std::copy(cost, cost + disparities_, out);
    l_min_ = sgmMinimum(out, disparities_);
    return;
  }
  // The min tree over the new L (M_r(p)) comes out of the cells' loop: the same value, one pass.
  l_min_ = sgmPathCells(cost, prev, prev_min, p1_, p2_, disparities_, out);
}

void SgmPathUnit::storePath(int centre) {
  if (!ram_) {
    // The M register (without it, at D / P = 1, the min tree feeds the cells directly).
    if (m_register_) m_ = l_min_;
    return;
  }
  // The L register with M_r beside it is the word: [kSgmFar, L, kSgmFar, M].
  l_[static_cast<std::size_t>(disparities_) + 2] = l_min_;
  ram_->write(centre, reinterpret_cast<const std::uint8_t*>(l_.data()));
}

long long SgmPathUnit::registerBits() const {
  // The L register, the M register (L with D / P >= 2) or the word registers after the RAM's output (0, 1 or 2;
  // the write data is the L register and the min tree: the M4K registers its write port itself).
  const long long word = static_cast<long long>(disparities_ + 1) * path_bits_;
  return static_cast<long long>(disparities_) * path_bits_ + (m_register_ ? path_bits_ : 0) +
         (rowPath() ? word_offset_ * word : 0);
}

MemoryFootprint SgmPathUnit::footprint() const {
  return rowPath() ? packIntoM4k(config_.max_width, (disparities_ + 1) * path_bits_) : MemoryFootprint{};
}

Resources SgmPathUnit::estimate() const {
  using namespace cost;
  const int b = path_bits_;
  Resources r;
  // Per cell: L(q, d) + P1 (its neighbours' cells share it), the 4-input min (3 comparators, 3 2:1 muxes), the
  // select of C alone when q lies outside V, - M and + C (registered in the L register).
  const Resources cell = adder(b, false) + comparator(b) * 3 + mux(2, b, false) * 3 + mux(2, b, false) +
                         adder(b, false) + adder(b, true);
  r += cell * disparities_;
  r += adder(b, false);  // M + P2
  // The min tree: D - 1 nodes, each a comparator and a 2:1 mux.
  r += (comparator(b) + mux(2, b, false)) * (disparities_ - 1);
  if (m_register_) r += cost::registerBits(b);
  if (rowPath()) {
    const int word = (disparities_ + 1) * b;
    r += memory(config_.max_width, word);
    // The word registers after the RAM's output (the write data needs none: the M4K registers its write port; the
    // read address is SgmAggregation's, shared by the row paths).
    r += cost::registerBits(static_cast<long long>(word_offset_) * word);
  }
  return r;
}

}  // namespace rtl
