// Dense band factorisations (LAPACK, OpenBLAS's under Debian's alternatives) of a sparse
// matrix under a given symmetric permutation: the solid's LU (dgbtrf, partial pivoting)
// and Cholesky (dpbtrf) when the sweep of solid/fill_ordering.hpp makes A_ff a narrow band.
//
// Within the band the factors are nearly dense (the sparse factorisations of the same
// ordering need 50-97 % of the band's flops), and the band's blocked dense kernels run
// faster per flop than CHOLMOD's supernodes or UMFPACK's fronts on these matrices.
// Cantilever at 4257 particles (8448 dofs; whole factorisation, best of 3, 5 runs of
// bench_solid_static on the 2-core VM, docs/solid-speed.md, "Session 14"):
//   * literal Cholesky: kd = 273, n kd² = 6.3e8 flops (CHOLMOD's count 6.1e8);
//     0.090-0.113 s against 0.110-0.148 s through CHOLMOD with the same sweep;
//   * ghost LU: half-bandwidths 405 / 403, 2 n kl ku = 2.8e9 flops (UMFPACK's 1.4e9);
//     0.169-0.196 s against 0.238-0.270 s through UMFPACK with the same sweep.
// The static solid of 1e5 particles (kd = 657): 6.4-7.2 s and 2.0 GiB in all; its
// factorisation 5.1 s against 9.4 s through CHOLMOD with the same sweep (one run).
//
// The LU's back-substitution is written here rather than taken from dgbtrs: it skips the
// part of each column of U that pivoting left empty (with few row interchanges, U keeps
// about ku superdiagonals of the kl + ku that dgbtrf reserves), so it reads about two
// thirds of the band.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "solid/spring_system.hpp"

namespace mpsfsi {

struct Bandwidth {
  int lower = 0, upper = 0;  // kl, ku of P A Pᵀ (for one stored triangle: the entries' reach either way)
};

// Half-bandwidths of P A Pᵀ, perm[k] = the row/column of A placed k-th.
Bandwidth band_of(const SparseMatrixD& A, std::span<const int> perm);

// The storage (doubles) and flops of a band LU of an n x n matrix with half-bandwidths bw
// (dgbtrf's storage: 2 kl + ku + 1 rows; flops without row interchanges, 2 n kl ku), and
// of a band Cholesky with half-bandwidth kd (kd + 1 rows; n kd² flops).
std::size_t band_entries(int n, Bandwidth bw);
double band_flops(int n, Bandwidth bw);
std::size_t band_cholesky_entries(int n, int kd);
double band_cholesky_flops(int n, int kd);

// min |d_j| / max |d_j| over a band's diagonal, d_j = ab[j ld + offset] (0 for an all-zero
// diagonal, 1 for n = 0): the pivot test of the band and envelope factorisations.
double diagonal_ratio(const double* ab, int n, std::size_t ld, std::size_t offset);

// Zeroed memory for a band, its own anonymous mapping, first touched by two threads and
// reused while large enough. (Fresh memory is what the band costs most besides the
// factorisation on the 2-core VM: 82 MB at 4257 particles took 0.10-0.16 s through the
// heap, whose huge pages stall on compaction, against 0.02-0.025 s this way, session 16.)
// The mapping is advised huge pages of its own (madvise; off with MPSFSI_NO_HUGEPAGES): on
// session 18's VM (AMD Zen 5) that took the ghost cantilever's envelope LU from
// 0.16-0.18 s to 0.06 s and the 1e5 solid's band Cholesky from 5.8 s to 3.8 s.
class BandStorage {
 public:
  BandStorage() = default;
  ~BandStorage();
  BandStorage(const BandStorage&) = delete;
  BandStorage& operator=(const BandStorage&) = delete;
  // `entries` zeroed doubles; throws std::bad_alloc if they cannot be mapped.
  double* zeroed(std::size_t entries);
  // Gives the memory back (a later zeroed maps it afresh).
  void release();

 private:
  double* p_ = nullptr;
  std::size_t capacity_ = 0;
};

class BandLU {
 public:
  // Factorises P A Pᵀ (A square, both triangles, perm a permutation of its rows). Returns
  // false if a pivot is exactly zero (then the factor is unusable); throws std::bad_alloc
  // if the band does not fit in memory.
  bool factorize(const SparseMatrixD& A, std::span<const int> perm, Bandwidth bw);
  // Solves A x = b in place (b: n entries).
  void solve(std::span<double> b) const;
  // min |u_jj| / max |u_jj| over U's diagonal. A rigid-body mode leaves a pivot at
  // rounding level (4.8e-14 for a free rotation of a 97 x 9 strip; 1e-4 with it held).
  double pivot_ratio() const;

 private:
  int n_ = 0, ldab_ = 1;
  Bandwidth bw_;
  BandStorage storage_;
  double* ab_ = nullptr;            // dgbtrf's band storage, column-major, ldab_ rows
  std::vector<int> ipiv_;           // dgbtrf's row interchanges (1-based)
  std::vector<int> top_;            // the first row of U's column j
  std::vector<int> perm_;           // perm[k]: A's row placed k-th
  mutable std::vector<double> y_;   // the permuted right-hand side
};

class BandCholesky {
 public:
  // Factorises P A Pᵀ = L Lᵀ from A's lower triangle (A symmetric; the entries of the
  // lower triangle only are read, whichever side of the diagonal perm puts them), with
  // half-bandwidth kd. Returns false if A is not positive definite (dpbtrf stops).
  bool factorize(const SparseMatrixD& lower, std::span<const int> perm, int kd);
  void solve(std::span<double> b) const;
  // (min/max diagonal of L)², the estimate CHOLMOD's rcond gives for its factor.
  double rcond() const;

 private:
  int n_ = 0, kd_ = 0;
  BandStorage storage_;
  double* ab_ = nullptr;  // dpbtrf's "L" storage: A(i, j), i >= j, at row i − j of column j
  std::vector<int> perm_;
  mutable std::vector<double> y_;
};

}  // namespace mpsfsi
