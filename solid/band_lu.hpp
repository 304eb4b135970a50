// A dense band LU (LAPACK's dgbtrf, partial pivoting) of a sparse matrix under a given
// symmetric permutation: the solid's LU when the sweep of solid/fill_ordering.hpp makes
// A_ff a narrow band.
//
// For the cantilever at 4257 particles (surface: ghost) the sweep gives half-bandwidths of
// 405 and 403 over 8448 dofs. The band holds about 2 n kl ku = 2.8e9 flops against 1.4e9
// for UMFPACK's sparse LU of the same ordering, but its blocked dense kernels (OpenBLAS
// dgemm on two threads) run at about 20 GFlop/s against UMFPACK's 5-7 on its fronts, so
// it factorises in 0.12-0.15 s against 0.29-0.38 s (same run, docs/solid.md "Session 14").
//
// The back-substitution is written here rather than taken from dgbtrs: it skips the
// columns of U that pivoting left empty (with few row interchanges, U keeps about ku
// superdiagonals of the kl + ku that dgbtrf reserves), so it reads about two thirds of
// the band.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "solid/spring_system.hpp"

namespace mpsfsi {

struct Bandwidth {
  int lower = 0, upper = 0;  // kl, ku of P A Pᵀ
};

// Half-bandwidths of P A Pᵀ, perm[k] = the row/column of A placed k-th.
Bandwidth band_of(const SparseMatrixD& A, std::span<const int> perm);

// The entries and flops of a band LU of an n x n matrix with half-bandwidths bw
// (dgbtrf's storage: 2 kl + ku + 1 rows; flops without row interchanges, 2 n kl ku).
std::size_t band_entries(int n, Bandwidth bw);
double band_flops(int n, Bandwidth bw);

class BandLU {
 public:
  BandLU() = default;
  ~BandLU();
  BandLU(const BandLU&) = delete;
  BandLU& operator=(const BandLU&) = delete;

  // Factorises P A Pᵀ (A square, perm a permutation of its rows). Returns false if a pivot
  // is exactly zero (then the factor is unusable) and throws std::bad_alloc if the band
  // does not fit in memory.
  bool factorize(const SparseMatrixD& A, std::span<const int> perm, Bandwidth bw);
  // Solves A x = b in place (b: n entries).
  void solve(std::span<double> b) const;
  // min |u_jj| / max |u_jj| over U's diagonal. A rigid-body mode leaves a pivot at
  // rounding level (4.8e-14 for a free rotation of a 97 x 9 strip; 1e-4 with it held).
  double pivot_ratio() const;
  int size() const { return n_; }

 private:
  int n_ = 0, ldab_ = 1;
  Bandwidth bw_;
  // dgbtrf's band storage, column-major, ldab_ rows: its own anonymous mapping, first
  // touched by two threads. (Fresh memory is what the band costs most besides dgbtrf on
  // the 2-core VM: 82 MB at 4257 particles took 0.10-0.16 s through the heap, whose huge
  // pages stall on compaction, against 0.02-0.025 s this way.)
  double* ab_ = nullptr;
  std::size_t ab_capacity_ = 0;     // doubles mapped at ab_
  std::vector<int> ipiv_;           // dgbtrf's row interchanges (1-based)
  std::vector<int> top_;            // the first row of U's column j
  std::vector<int> perm_;           // perm[k]: A's row placed k-th
  mutable std::vector<double> y_;   // the permuted right-hand side
};

}  // namespace mpsfsi
