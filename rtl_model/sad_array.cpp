#include "sad_array.hpp"

#include <algorithm>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#include <immintrin.h>
#define STEREO_AVX2_COLUMN_COSTS 1
#endif

#include "window_sum.hpp"

namespace rtl {

SadArray::SadArray(sc_core::sc_module_name name, const stereo::PipelineConfig& config)
    : SadArray(name, config, MatchingCost::of(config)) {}

SadArray::SadArray(sc_core::sc_module_name name, const stereo::PipelineConfig& config, MatchingCost cost)
    : ClockedBlock(name, clk),
      window("window", config, cost),
      units("unit", static_cast<std::size_t>(config.parallel_units),
            [&config, cost](const char* unit_name, std::size_t i) {
              return new SadUnit(unit_name, config, static_cast<int>(i), cost);  // sc_vector owns its elements
            }),
      config_(config),
      cost_(cost),
      parallel_units_(config.parallel_units),
      lanes_(config.sad.window <= kNarrowLanes ? kNarrowLanes : kColumnLanes),
      cost_mask_(config.costBits() >= 32 ? 0xFFFFFFFFu : ((1u << config.costBits()) - 1u)),
      history_address_(static_cast<std::size_t>(config.sweeps()), 0),
      column_cost_(static_cast<std::size_t>(config.parallel_units), 0),
      state_(static_cast<std::size_t>(config.sweeps()) * (config.sad.window + 1) * config.parallel_units, 0) {
  out_.cost.assign(static_cast<std::size_t>(config.parallel_units), 0);
  for (std::size_t u = 0; u < units.size(); ++u) units[u].attachRegisters(&column_cost_[u], &state_[u]);
}

long long SadArray::registerBits() const {
  long long bits = window.registerBits();
  for (const SadUnit& u : units) bits += u.registerBits(config_);
  return bits;
}

Resources SadArray::estimate() const {
  Resources r = window.estimate() + cost::registerBits(3LL * cost::slotControlBits(config_));
  for (const SadUnit& u : units) r += u.estimate();
  return r;
}

void SadArray::trace(sc_core::sc_trace_file* tf) const {
  for (const SadUnit& u : units) u.trace(tf);
}

namespace {

// Sum of |a[k] - b[k]| over 16 lanes: one SSE2 instruction (psadbw) where the compiler targets x86-64, else the
// plain loop.
inline std::uint32_t sad16(const std::uint8_t* a, const std::uint8_t* b) {
#if defined(__SSE2__)
  const __m128i s = _mm_sad_epu8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(a)),
                                 _mm_loadu_si128(reinterpret_cast<const __m128i*>(b)));
  return static_cast<std::uint32_t>(_mm_cvtsi128_si32(s) + _mm_extract_epi16(s, 4));
#else
  std::uint32_t sum = 0;
  for (int k = 0; k < kNarrowLanes; ++k) {
    const int diff = static_cast<int>(a[k]) - static_cast<int>(b[k]);
    sum += static_cast<std::uint32_t>(diff < 0 ? -diff : diff);
  }
  return sum;
#endif
}

#if defined(STEREO_AVX2_COLUMN_COSTS)
// Eight units at a time with AVX2 (built for it alone; columnCostsOver calls it where the CPU has AVX2): each
// vpsadbw takes two units' 16-lane columns against the left column in both halves, giving each unit's two 8-lane
// sums; the halves are added pairwise and the eight sums put in unit order and stored at once. Returns the units
// done (a multiple of 8); the caller does the rest.
// Units u and u + 1: the right column of u in the low half, that of u + 1 (stride bytes lower) in the high half;
// the result is [u low, u high | u+1 low, u+1 high], 64 bits each.
[[gnu::target("avx2"), gnu::always_inline]] inline __m256i sad2(__m256i lv, const std::uint8_t* r,
                                                               std::ptrdiff_t stride) {
  const __m256i rr =
      _mm256_inserti128_si256(_mm256_castsi128_si256(_mm_loadu_si128(reinterpret_cast<const __m128i*>(r))),
                              _mm_loadu_si128(reinterpret_cast<const __m128i*>(r - stride)), 1);
  return _mm256_sad_epu8(lv, rr);
}

[[gnu::target("avx2")]] int narrowColumnCostsAvx2(const std::uint8_t* l, const std::uint8_t* right,
                                                   std::ptrdiff_t stride, int units, std::uint32_t* out) {
  const __m256i lv = _mm256_broadcastsi128_si256(_mm_loadu_si128(reinterpret_cast<const __m128i*>(l)));
  const __m256i order = _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7);
  int u = 0;
  for (; u + 8 <= units; u += 8, right -= 8 * stride) {
    const __m256i t0 = sad2(lv, right, stride), t1 = sad2(lv, right - 2 * stride, stride),
                  t2 = sad2(lv, right - 4 * stride, stride), t3 = sad2(lv, right - 6 * stride, stride);
    // [u0, u2 | u1, u3] and [u4, u6 | u5, u7] as 64-bit sums.
    const __m256i a = _mm256_add_epi64(_mm256_unpacklo_epi64(t0, t1), _mm256_unpackhi_epi64(t0, t1));
    const __m256i b = _mm256_add_epi64(_mm256_unpacklo_epi64(t2, t3), _mm256_unpackhi_epi64(t2, t3));
    // Their low 32 bits: [u0, u2, u4, u6 | u1, u3, u5, u7], then in unit order.
    const __m256 lo = _mm256_shuffle_ps(_mm256_castsi256_ps(a), _mm256_castsi256_ps(b), _MM_SHUFFLE(2, 0, 2, 0));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + u),
                        _mm256_permutevar8x32_epi32(_mm256_castps_si256(lo), order));
  }
  return u;
}

bool cpuHasAvx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}
#endif

// Column costs of `units` consecutive disparities from first_disparity: for each, the sum over the column's lanes
// of |L - R| (lanes beyond the window are 0 on both sides, so they add nothing).
template <int Lanes>
void columnCostsOver(const std::uint8_t* left, const WindowRegisters& window, int first_disparity, int units,
                     std::uint32_t* out) {
  static_assert(Lanes % kNarrowLanes == 0, "lanes come in groups of 16");
  std::uint8_t l[Lanes];  // a local copy: the compiler keeps it in registers across the loop
  std::copy(left, left + Lanes, l);
  // Consecutive disparities' right columns lie window.stride() bytes apart, falling (WindowRegisters::rightColumn).
  const std::ptrdiff_t stride = window.stride();
  const std::uint8_t* right = window.rightColumn(first_disparity);
  int u = 0;
#if defined(STEREO_AVX2_COLUMN_COSTS)
  if (Lanes == kNarrowLanes && cpuHasAvx2()) {
    u = narrowColumnCostsAvx2(l, right, stride, units, out);
    right -= u * stride;
  }
#endif
#if defined(__SSE2__)
  if (Lanes == kNarrowLanes) {
    // Four units at a time: four psadbw, their two halves added pairwise, the four sums stored at once.
    const __m128i lv = _mm_loadu_si128(reinterpret_cast<const __m128i*>(l));
    const auto sad = [&lv](const std::uint8_t* r) {
      return _mm_sad_epu8(lv, _mm_loadu_si128(reinterpret_cast<const __m128i*>(r)));
    };
    for (; u + 4 <= units; u += 4, right -= 4 * stride) {
      const __m128i s0 = sad(right), s1 = sad(right - stride), s2 = sad(right - 2 * stride),
                    s3 = sad(right - 3 * stride);
      const __m128i s01 = _mm_add_epi64(_mm_unpacklo_epi64(s0, s1), _mm_unpackhi_epi64(s0, s1));
      const __m128i s23 = _mm_add_epi64(_mm_unpacklo_epi64(s2, s3), _mm_unpackhi_epi64(s2, s3));
      const __m128 sums = _mm_shuffle_ps(_mm_castsi128_ps(s01), _mm_castsi128_ps(s23), _MM_SHUFFLE(2, 0, 2, 0));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(out + u), _mm_castps_si128(sums));
    }
  }
#endif
  for (; u < units; ++u, right -= stride) {
    std::uint32_t sum = 0;
    for (int k = 0; k < Lanes; k += kNarrowLanes) sum += sad16(l + k, right + k);
    out[u] = sum;
  }
}

}  // namespace

void SadArray::clear() {
  window.clear();
  std::fill(history_address_.begin(), history_address_.end(), 0);
  std::fill(column_cost_.begin(), column_cost_.end(), 0);
  std::fill(state_.begin(), state_.end(), 0);
  stage1_slot_ = stage2_slot_ = Slot{};
  out_.slot = Slot{};
}

void SadArray::computeColumnCosts(int first_disparity) {
  if (lanes_ == kNarrowLanes)
    columnCostsOver<kNarrowLanes>(window.leftColumn(), window, first_disparity, parallel_units_, column_cost_.data());
  else
    columnCostsOver<kColumnLanes>(window.leftColumn(), window, first_disparity, parallel_units_, column_cost_.data());
}

namespace {

// The window-sum stage of p units: slideWindowSum (window_sum.hpp) for each, and S goes to the output register.
// The four arrays never overlap. Built twice (AVX2 and baseline x86-64, chosen when the program loads) where the
// compiler supports it: the loop is the array's per-unit work.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
[[gnu::target_clones("avx2", "default")]]
#endif
void accumulateUnits(std::uint32_t* __restrict sum, std::uint32_t* __restrict oldest,
                     const std::uint32_t* __restrict column, std::uint32_t* __restrict cost, std::size_t p,
                     std::uint32_t mask) {
  for (std::size_t u = 0; u < p; ++u) {
    const std::uint32_t s = slideWindowSum(sum[u], oldest[u], column[u], mask);
    sum[u] = s;
    cost[u] = s;
  }
}

}  // namespace

void SadArray::accumulate(int group) {
  // Every unit of the group: S = S + C(x) - C(x - w), and C(x) replaces C(x - w) in the history ring.
  const std::size_t p = static_cast<std::size_t>(parallel_units_);
  int& address = history_address_[static_cast<std::size_t>(group)];
  std::uint32_t* sum = &state_[static_cast<std::size_t>(group) * (config_.sad.window + 1) * p];
  std::uint32_t* oldest = sum + (1 + static_cast<std::size_t>(address)) * p;
  accumulateUnits(sum, oldest, column_cost_.data(), out_.cost.data(), p, cost_mask_);
  address = address + 1 == config_.sad.window ? 0 : address + 1;
}

void SadArray::computeHammingColumnCosts(int first_disparity) {
  // Each unit: the sum over the w rows of popcount(left vector ^ right vector).
  const int w = config_.sad.window;
  const CensusVector* left = window.leftCensus();
  for (int u = 0; u < parallel_units_; ++u) {
    const CensusVector* right = window.rightCensus(first_disparity + u);
    std::uint32_t sum = 0;
    for (int i = 0; i < w; ++i) sum += static_cast<std::uint32_t>(hammingDistance(left[i], right[i]));
    column_cost_[static_cast<std::size_t>(u)] = sum;
  }
}

void SadArray::tickCensus() {
  if (reset.read()) {
    clear();
    costs.write(out_);
    return;
  }
  // The same three stages as tick(), on census columns.
  out_.slot = stage2_slot_;
  if (stage2_slot_.work) accumulate(stage2_slot_.group);
  if (stage1_slot_.work) computeHammingColumnCosts(stage1_slot_.group * parallel_units_);
  stage2_slot_ = stage1_slot_;
  const CensusColumnBeat& left = left_census->read();
  if (left.slot.new_column) window.shiftCensus(left.v.data(), right_census->read().v.data());
  stage1_slot_ = left.slot;
  costs.write(out_);
}

void SadArray::tick() {
  if (cost_.census) {
    tickCensus();
    return;
  }
  if (reset.read()) {
    clear();
    costs.write(out_);
    return;
  }
  // Stage 3: window sums from the column costs registered at the previous edge.
  out_.slot = stage2_slot_;
  if (stage2_slot_.work) accumulate(stage2_slot_.group);
  // Stage 2: column costs from the window registers loaded at the previous edge.
  if (stage1_slot_.work) computeColumnCosts(stage1_slot_.group * parallel_units_);
  stage2_slot_ = stage1_slot_;
  // Stage 1: window registers.
  const ColumnBeat& left = left_column.read();
  if (left.slot.new_column) window.shift(left.px.data(), right_column.read().px.data());
  stage1_slot_ = left.slot;
  costs.write(out_);
}

}  // namespace rtl
