#include "column_costs.hpp"

#include <algorithm>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#include <immintrin.h>
#define STEREO_AVX2_COLUMN_COSTS 1
#endif

#include "stream.hpp"

namespace rtl {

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
// Units u and u + 1: the right column of u in the low half, that of u + 1 (stride bytes lower) in the high half;
// the result is [u low, u high | u+1 low, u+1 high], 64 bits each.
[[gnu::target("avx2"), gnu::always_inline]] inline __m256i sad2(__m256i lv, const std::uint8_t* r,
                                                               std::ptrdiff_t stride) {
  const __m256i rr =
      _mm256_inserti128_si256(_mm256_castsi128_si256(_mm_loadu_si128(reinterpret_cast<const __m128i*>(r))),
                              _mm_loadu_si128(reinterpret_cast<const __m128i*>(r - stride)), 1);
  return _mm256_sad_epu8(lv, rr);
}

// Eight units at a time with AVX2 (built for it alone; columnCostsOver calls it where the CPU has AVX2): each
// vpsadbw takes two units' 16-lane columns against the left column in both halves, giving each unit's two 8-lane
// sums; the halves are added pairwise and the eight sums put in unit order and stored at once. Returns the units
// done (a multiple of 8); the caller does the rest.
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

#endif

template <int Lanes>
void columnCostsOver(const std::uint8_t* left, const std::uint8_t* right, std::ptrdiff_t stride, int units,
                     std::uint32_t* out, ColumnKernel kernel) {
  static_assert(Lanes % kNarrowLanes == 0, "lanes come in groups of 16");
  std::uint8_t l[Lanes];  // a local copy: the compiler keeps it in registers across the loop
  std::copy(left, left + Lanes, l);
  int u = 0;
#if defined(STEREO_AVX2_COLUMN_COSTS)
  if (Lanes == kNarrowLanes && kernel == ColumnKernel::kBest && columnCostsUseAvx2()) {
    u = narrowColumnCostsAvx2(l, right, stride, units, out);
    right -= u * stride;
  }
#endif
#if defined(__SSE2__)
  if (Lanes == kNarrowLanes && kernel != ColumnKernel::kScalar) {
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

bool columnCostsUseAvx2() {
#if defined(STEREO_AVX2_COLUMN_COSTS)
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}

void columnCosts(const std::uint8_t* left, const std::uint8_t* right, std::ptrdiff_t stride, int lanes, int units,
                 std::uint32_t* out, ColumnKernel kernel) {
  if (lanes == kNarrowLanes)
    columnCostsOver<kNarrowLanes>(left, right, stride, units, out, kernel);
  else
    columnCostsOver<kColumnLanes>(left, right, stride, units, out, kernel);
}

}  // namespace rtl
