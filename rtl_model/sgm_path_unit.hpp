// SgmPathUnit: one path r of the semi-global aggregation (SgmAggregation owns one per enabled path). Per pixel p,
// with q = p - r (stereo::sgm_path::kDx, kDy), its D path cells compute at once
//   L_r(p, d) = C(p, d) + min(L_r(q, d), L_r(q, d - 1) + P1, L_r(q, d + 1) + P1, M_r(q) + P2) - M_r(q)
// (L_r(p, d) = C(p, d) when q lies outside V; the d - 1 / d + 1 terms left out at the ends of [0, D)) into the
// path register L, and a D-input min tree gives M_r(p) = min over d of L_r(p, d). Every value is
// sgmPathBits() = bitsFor(maxCost + P2) wide: nothing saturates (stereo/sad_config.hpp states the bound).
//
// Where L_r(q) comes from:
// - L (q = the previous pixel of the row): the path register itself. With D / P = 1 this is a one-cycle loop,
//   L register -> min tree (M_L(q)) -> cells -> L register; with D / P >= 2 an M register after the min tree
//   splits it into two cycles (M loads the edge after L, the next pixel's cells run D / P >= 2 edges after L).
// - TL, T, TR (q in the row above): an M4K memory of max_width words, one per column: the D path costs and
//   M_r (stored, so the read side needs no min tree), (D + 1) sgmPathBits() bits. For each pixel (in raster order of
//   the centres, every work pixel) the unit reads column xc + 1 (0 after the last column) at the pixel's last
//   group and writes L_r(p), M_r(p) at column xc two edges later. The words of columns xc + 1, xc and xc - 1
//   are the RAM's output register and the one or two word registers after it: TR takes the output register,
//   T one register, TL two. A read never meets a word this row has already overwritten: column a is read by
//   centre a - 1, before centre a of the same row writes it, and after centre a of the row above did: that write
//   happened W - 1 pixels earlier, at least (W - 1) D / P edges, which is more than the two edges from the
//   writer's last group to its write as long as (W - 1) D / P >= 3 (PipelineConfig::sgmMinWidth(); the
//   controller refuses narrower frames with row paths, as PipelineConfig::validateFrame does).
// Latency: part of SgmAggregation's (the L register loads the edge after the pixel's last group).
// Cost per path: D cells, each an adder L(q, d) + P1 (shared by the neighbours' cells), a 4-input min as 3
// comparators and 3 2:1 muxes, the q-outside-V select, a subtractor (- M) and an adder (+ C) into the L register;
// one adder M + P2; the min tree of D - 1 comparators and 2:1 muxes (+ the M register with D / P >= 2 on L);
// row paths: the M4K memory (cost::memory) and the word registers (estimate()); no write-data or address register
// (the M4K registers its write port and read address; the Verilog twin, hdl/sgm_path_unit.v, confirms the count). The
// read address xc + 1 is SgmAggregation's, one incrementer for every row path.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "m4k_ram.hpp"
#include "resources.hpp"
#include "stereo/config.hpp"

namespace rtl {

// The path cells over n disparities, combinational: out[d] = cost[d] + min(prev[d], prev[d - 1] + p1,
// prev[d + 1] + p1, prev_min + p2) - prev_min, with prev indexed from -1 to n: prev[-1] and prev[n] hold
// kSgmFar so the ends need no test (one loop the compiler vectorises). Returns the smallest out[d] (the min tree
// over the new L, M_r(p), computed in the same pass).
inline constexpr std::uint32_t kSgmFar = 1u << 30;  // above any L_r + P1 (both below 2^23)
std::uint32_t sgmPathCells(const std::uint32_t* cost, const std::uint32_t* prev, std::uint32_t prev_min,
                           std::uint32_t p1, std::uint32_t p2, int n, std::uint32_t* out);
// The min tree's result: the smallest of v[0 .. n).
std::uint32_t sgmMinimum(const std::uint32_t* v, int n);

class SgmPathUnit {
 public:
  // path: the bit index i of stereo::sgm_path::kOrder.
  SgmPathUnit(const stereo::PipelineConfig& config, int path);

  int path() const { return path_; }
  bool rowPath() const { return stereo::sgm_path::kDy[path_] != 0; }
  // The pixel's last group (SgmAggregation's stage 0): the row paths read the word of column `address`.
  void readAhead(int address);
  // Stage 1: the cells load L_r(p) from the pixel's costs (D values) and, with q_in, L_r(q); the row paths' word
  // registers shift.
  void loadPath(const std::uint32_t* cost, bool q_in);
  // Stage 2: the M register loads min L (L path, D / P >= 2), or the memory takes L_r(p), M_r(p) at column `centre`.
  void storePath(int centre);
  // The path register: L_r(p, 0 .. D - 1).
  const std::uint32_t* costs() const { return l_.data() + 1; }
  void clear();  // the registers (a memory keeps its words: the region bits make stale ones unreachable)

  long long registerBits() const;
  MemoryFootprint footprint() const;
  Resources estimate() const;

 private:
  stereo::PipelineConfig config_;
  const int path_;
  const int disparities_;
  const int path_bits_;
  const std::uint32_t p1_, p2_;
  const bool m_register_;  // L path with D / P >= 2
  const int word_offset_;  // row paths: 0 (TR: the RAM's output), 1 (T) or 2 (TL) word registers back
  std::vector<std::uint32_t> l_;  // the L register, [kSgmFar, L(0 .. D - 1), kSgmFar, M] (M: row paths' word)
  std::uint32_t l_min_ = kSgmFar; // the min tree's output: min over d of the L register (M_r(p))
  std::uint32_t m_ = 0;           // the M register
  std::unique_ptr<M4kRam> ram_;   // row paths: words [kSgmFar, L(0 .. D - 1), kSgmFar, M] (the pads are the model's)
  std::vector<std::vector<std::uint32_t>> words_;  // the RAM's output and the word registers, a ring
  int words_head_ = 0;
  std::vector<std::uint32_t> store_;  // L: the old L the cells read (traded with l_ at every load)
};

}  // namespace rtl
