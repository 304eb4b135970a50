// The inner loop of the neighbour search (common/neighbour_list.cpp): of a
// contiguous range of candidates in the cell grid's sorted order, keep those
// within the radius. With AVX-512 it runs 8 candidates at a time and
// compacts them with compress stores; with AVX2 and FMA (no AVX-512, e.g.
// AMD Zen 2) 4 at a time, compacted by a permutation looked up from the
// mask; the scalar loop is the same predicate and the same arithmetic
// (squared_distance), so all three give the same bits.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "common/vec.hpp"

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#define MPSFSI_AVX512_CANDIDATES 1
#elif defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#define MPSFSI_AVX2_CANDIDATES 1
#endif

namespace mpsfsi {

// |d|^2 as the neighbour search computes it: one fused multiply-add where
// the target has one, so that the vector loop below rounds the same way.
inline double squared_distance(const Vec2& d) {
#if defined(__FMA__)
  return std::fma(d.x, d.x, d.y * d.y);
#else
  return d.x * d.x + d.y * d.y;
#endif
}

// Appends to sj / sr (from slot m on) the index sorted[k] and the squared
// distance r2 = |spos[k] - xi|^2 of every k in [a, b) with r2 < re2 and
// sorted[k] != self, in increasing k; returns the new count. sj and sr need
// room for m + (b - a) entries.
inline std::size_t filter_candidates_scalar(const Vec2* spos, const std::uint32_t* sorted, std::uint32_t a,
                                            std::uint32_t b, const Vec2& xi, double re2, std::uint32_t self,
                                            std::uint32_t* sj, double* sr, std::size_t m) {
  // Written whether it passes or not, then the count advances without a
  // branch (about half the candidates pass: a branch would be mispredicted often).
  for (std::uint32_t k = a; k < b; ++k) {
    const double r2 = squared_distance(spos[k] - xi);
    sj[m] = sorted[k];
    sr[m] = r2;
    m += static_cast<std::size_t>((r2 < re2) & (sorted[k] != self));
  }
  return m;
}

// Which loop filter_candidates uses in this build: "AVX-512", "AVX2" or "scalar".
constexpr const char* filter_candidates_loop() {
#if defined(MPSFSI_AVX512_CANDIDATES)
  return "AVX-512";
#elif defined(MPSFSI_AVX2_CANDIDATES)
  return "AVX2";
#else
  return "scalar";
#endif
}

#ifdef MPSFSI_AVX2_CANDIDATES
namespace candidate_filter_detail {
// For each 4-bit keep mask, the 32-bit lanes that move the kept entries to
// the front in order: `pairs` for 4 doubles (two lanes each), `singles` for
// 4 32-bit indices. Lanes past the kept ones are don't-cares (0).
struct CompressTable {
  std::array<std::array<std::int32_t, 8>, 16> pairs{}, singles{};
};
constexpr CompressTable make_compress_table() {
  CompressTable t;
  for (int mask = 0; mask < 16; ++mask) {
    int n = 0;
    for (int lane = 0; lane < 4; ++lane)
      if (mask & (1 << lane)) {
        t.pairs[mask][2 * n] = 2 * lane;
        t.pairs[mask][2 * n + 1] = 2 * lane + 1;
        t.singles[mask][n] = lane;
        ++n;
      }
  }
  return t;
}
inline constexpr CompressTable kCompress = make_compress_table();

// Stores the lanes of `values` and `ids` whose bit is set in `keep`, in lane
// order, at sr / sj (always writing 4 entries of each) and returns how many
// were kept: AVX2 has no compress store, so a permutation from the table
// moves the kept lanes to the front.
inline std::size_t compress_store(int keep, __m256d values, __m128i ids, std::uint32_t* sj, double* sr) {
  const __m256i pd_perm = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(kCompress.pairs[keep].data()));
  const __m256i id_perm = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(kCompress.singles[keep].data()));
  _mm256_storeu_pd(sr, _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(values), pd_perm)));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(sj),
                   _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(_mm256_castsi128_si256(ids), id_perm)));
  return static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(keep)));
}

// Candidates [a, a + 4 q) of filter_candidates, 4 at a time; returns the new
// count. Each step stores 4 entries at m and advances m by the kept ones, so
// it writes at most m + 3 < m0 + (b - a): within the room the caller gives.
inline std::size_t filter_avx2(const Vec2* spos, const std::uint32_t* sorted, std::uint32_t a, std::uint32_t q,
                               const Vec2& xi, double re2, std::uint32_t self, std::uint32_t* sj, double* sr,
                               std::size_t m) {
  static_assert(sizeof(Vec2) == 2 * sizeof(double), "Vec2 must be two packed doubles");
  const __m256d vx = _mm256_set1_pd(xi.x), vy = _mm256_set1_pd(xi.y), vre2 = _mm256_set1_pd(re2);
  const __m128i vself = _mm_set1_epi32(static_cast<int>(self));
  const double* p = &spos[0].x;
  for (std::uint32_t s = 0; s < q; ++s) {
    const std::size_t k = a + 4u * static_cast<std::size_t>(s);
    const __m256d p0 = _mm256_loadu_pd(p + 2 * k);      // x0 y0 x1 y1
    const __m256d p1 = _mm256_loadu_pd(p + 2 * k + 4);  // x2 y2 x3 y3
    // unpack gives x0 x2 x1 x3; the lane permutation 0 2 1 3 puts them in order.
    const __m256d dx = _mm256_sub_pd(_mm256_permute4x64_pd(_mm256_unpacklo_pd(p0, p1), 0xD8), vx);
    const __m256d dy = _mm256_sub_pd(_mm256_permute4x64_pd(_mm256_unpackhi_pd(p0, p1), 0xD8), vy);
    const __m256d r2 = _mm256_fmadd_pd(dx, dx, _mm256_mul_pd(dy, dy));  // as squared_distance
    const __m128i ids = _mm_loadu_si128(reinterpret_cast<const __m128i*>(sorted + k));
    const int near = _mm256_movemask_pd(_mm256_cmp_pd(r2, vre2, _CMP_LT_OQ));
    const int is_self = _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(ids, vself)));
    const int keep = near & ~is_self;
    m += compress_store(keep, r2, ids, sj + m, sr + m);
  }
  return m;
}

// restrict_kept's loop over [0, 4 q), 4 entries at a time (the same
// compaction as filter_avx2).
inline std::size_t restrict_avx2(const std::uint32_t* index, const double* distance, std::size_t q, double re,
                                 std::uint32_t* sj, double* sr) {
  const __m256d vre = _mm256_set1_pd(re);
  std::size_t m = 0;
  for (std::size_t s = 0; s < q; ++s) {
    const __m256d r = _mm256_loadu_pd(distance + 4 * s);
    const __m128i ids = _mm_loadu_si128(reinterpret_cast<const __m128i*>(index + 4 * s));
    const int keep = _mm256_movemask_pd(_mm256_cmp_pd(r, vre, _CMP_LT_OQ));
    m += compress_store(keep, r, ids, sj + m, sr + m);
  }
  return m;
}
}  // namespace candidate_filter_detail
#endif

// The rows of a shorter radius from a longer one's (restrict_neighbour_list):
// copies to sj / sr, in order, the index[k] and distance[k] of the k < len
// with distance[k] < re; returns how many. sj and sr need room for len
// entries. With AVX2, 4 at a time; the same entries either way.
inline std::size_t restrict_kept(const std::uint32_t* index, const double* distance, std::size_t len, double re,
                                 std::uint32_t* sj, double* sr) {
  std::size_t m = 0, k = 0;
#ifdef MPSFSI_AVX2_CANDIDATES
  m = candidate_filter_detail::restrict_avx2(index, distance, len / 4, re, sj, sr);
  k = len - len % 4;
#endif
  for (; k < len; ++k) {  // branch-free, as filter_candidates_scalar
    sj[m] = index[k];
    sr[m] = distance[k];
    m += static_cast<std::size_t>(distance[k] < re);
  }
  return m;
}

// filter_candidates_scalar's result, 8 candidates per step with AVX-512
// (about 2x faster on the dam break's 4.0 l0 list, session 7), 4 per step
// with AVX2 (the last b - a mod 4 by the scalar loop), else the scalar loop.
inline std::size_t filter_candidates(const Vec2* spos, const std::uint32_t* sorted, std::uint32_t a, std::uint32_t b,
                                     const Vec2& xi, double re2, std::uint32_t self, std::uint32_t* sj, double* sr,
                                     std::size_t m) {
#ifdef MPSFSI_AVX512_CANDIDATES
  static_assert(sizeof(Vec2) == 2 * sizeof(double), "Vec2 must be two packed doubles");
  const __m512d vx = _mm512_set1_pd(xi.x), vy = _mm512_set1_pd(xi.y), vre2 = _mm512_set1_pd(re2);
  const __m256i vself = _mm256_set1_epi32(static_cast<int>(self));
  const __m512i even = _mm512_setr_epi64(0, 2, 4, 6, 8, 10, 12, 14);
  const __m512i odd = _mm512_setr_epi64(1, 3, 5, 7, 9, 11, 13, 15);
  const double* p = &spos[0].x;
  for (std::uint32_t k = a; k < b; k += 8) {
    const std::uint32_t left = b - k;  // >= 1
    const auto lanes = static_cast<__mmask8>(left >= 8 ? 0xFFu : (1u << left) - 1u);
    // Positions k .. k+7 as 16 doubles (x, y interleaved) in two registers;
    // masked-off lanes are not read (no fault past the end).
    const std::uint32_t doubles = left >= 8 ? 16u : 2u * left;
    const auto lo = static_cast<__mmask8>(doubles >= 8 ? 0xFFu : (1u << doubles) - 1u);
    const auto hi = static_cast<__mmask8>(doubles >= 16 ? 0xFFu : doubles > 8 ? (1u << (doubles - 8)) - 1u : 0u);
    const __m512d p0 = _mm512_maskz_loadu_pd(lo, p + 2 * static_cast<std::size_t>(k));
    const __m512d p1 = _mm512_maskz_loadu_pd(hi, p + 2 * static_cast<std::size_t>(k) + 8);
    const __m512d dx = _mm512_sub_pd(_mm512_permutex2var_pd(p0, even, p1), vx);
    const __m512d dy = _mm512_sub_pd(_mm512_permutex2var_pd(p0, odd, p1), vy);
    const __m512d r2 = _mm512_fmadd_pd(dx, dx, _mm512_mul_pd(dy, dy));
    const __m256i ids = _mm256_maskz_loadu_epi32(lanes, sorted + k);
    const __mmask8 keep = _mm512_mask_cmp_pd_mask(lanes, r2, vre2, _CMP_LT_OQ) &
                          _mm256_mask_cmpneq_epi32_mask(lanes, ids, vself);
    _mm256_mask_compressstoreu_epi32(sj + m, keep, ids);
    _mm512_mask_compressstoreu_pd(sr + m, keep, r2);
    m += static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(keep)));
  }
  return m;
#elif defined(MPSFSI_AVX2_CANDIDATES)
  const std::uint32_t q = b > a ? (b - a) / 4 : 0;
  m = candidate_filter_detail::filter_avx2(spos, sorted, a, q, xi, re2, self, sj, sr, m);
  return filter_candidates_scalar(spos, sorted, a + 4 * q, b, xi, re2, self, sj, sr, m);
#else
  return filter_candidates_scalar(spos, sorted, a, b, xi, re2, self, sj, sr, m);
#endif
}

}  // namespace mpsfsi
