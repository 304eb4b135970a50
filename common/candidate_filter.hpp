// The inner loop of the neighbour search (common/neighbour_list.cpp): of a
// contiguous range of candidates in the cell grid's sorted order, keep those
// within the radius. With AVX-512 it runs 8 candidates at a time and
// compacts them with compress stores; the scalar loop is the same predicate
// and the same arithmetic (squared_distance), so both give the same bits.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "common/vec.hpp"

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#define MPSFSI_AVX512_CANDIDATES 1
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

// Whether filter_candidates uses the AVX-512 loop in this build.
constexpr bool filter_candidates_vectorised() {
#ifdef MPSFSI_AVX512_CANDIDATES
  return true;
#else
  return false;
#endif
}

// filter_candidates_scalar's result, 8 candidates per step with AVX-512
// (about 2x faster on the dam break's 4.0 l0 list, session 7), else the scalar loop.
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
#else
  return filter_candidates_scalar(spos, sorted, a, b, xi, re2, self, sj, sr, m);
#endif
}

}  // namespace mpsfsi
