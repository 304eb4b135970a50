// LU without row interchanges of a sparse matrix under a given symmetric permutation,
// computed densely on the matrix's envelope: the solid's LU for the ghost-surface matrix
// (solid/ghost_surface.hpp) when the sweep of solid/fill_ordering.hpp makes it a band.
//
// Why. Under the sweep the ghost matrix's half-bandwidths (405 / 403 at 4257 particles)
// are set by a few rows and columns only: the equations of the four particle rows next to
// the top and the bottom reach six lattice columns through the ghosts' extrapolation, all
// the others four (273). Without row interchanges, elimination keeps the row envelope of
// the lower triangle (row i's entries start at column first_i) and the column envelope of
// the upper (column j's at row top_j): the update of pivot k touches rows with
// first_i ≤ k and columns with top_j ≤ k only. At 4257 particles that is 1.39e9 flops
// against 2.76e9 for the band LU with partial pivoting (dgbtrf, solid/band_factor.hpp).
//
// How. Right-looking, in panels of kPanel columns, on a dense band with kPanel more
// diagonals each way than the matrix (room for the blocks' corners). Each panel: its LU
// (recursively halved, the halves joined by dtrsm and dgemm), then dtrsm for its rows of U
// and dgemm for the trailing update, both over the runs of rows below and columns right
// of the panel that lie in the envelope only. With lookahead on the OpenMP threads: thread
// 0 updates the next panel's columns and factorises that panel while the team updates the
// other columns in chunks of kChunk, each BLAS call on one thread (solid/blas_threads.hpp).
// At 4257 particles the loop over the panels takes 0.056-0.071 s this way, against
// 0.075-0.097 s with the panels in sequence and OpenBLAS's two threads in each call.
//
// Without pivoting an LU is stable when the factors stay small. The factorisation tracks
// the growth max|L| max|U| / max|A| (|L||U| bounds its backward error) and gives up, to
// let the caller take the LU with partial pivoting, when it exceeds kMaxGrowth or a pivot
// vanishes. On the ghost cantilever at 4257 particles the growth is 68 and the solution
// agrees with dgbtrf's to 7e-12 (relative, max norm).
#pragma once

#include <span>
#include <utility>
#include <vector>

#include "solid/band_factor.hpp"

namespace mpsfsi {

// The envelope of P A Pᵀ (perm[k] = the row/column of A placed k-th).
struct Envelope {
  std::vector<int> first;  // first[i]: the first column of row i's entries (≤ i)
  std::vector<int> top;    // top[j]: the first row of column j's entries (≤ j)
  Bandwidth bw;            // max i − first[i], max j − top[j]
  double flops = 0.0;      // of the LU without row interchanges within the envelope
};
Envelope envelope_of(const SparseMatrixD& A, std::span<const int> perm);

class EnvelopeLU {
 public:
  static constexpr int kPanel = 64;
  static constexpr int kChunk = 128;  // columns of the trailing update per task
  static constexpr double kMaxGrowth = 1e4;

  // Factorises P A Pᵀ = L U (A square, both triangles; env = envelope_of(A, perm)).
  // Returns false if a pivot vanished or the growth exceeded kMaxGrowth: then the factor
  // is unusable and an LU with row interchanges is needed. Throws std::bad_alloc if the
  // band does not fit in memory.
  bool factorize(const SparseMatrixD& A, std::span<const int> perm, const Envelope& env);
  // Whether factorize may use the lookahead on the OpenMP threads (default true); false:
  // the panels in sequence, each BLAS call with the BLAS's own threads (for comparison).
  void set_lookahead(bool on) { lookahead_ = on; }
  // Solves A x = b in place (b: n entries).
  void solve(std::span<double> b) const;
  // min |u_jj| / max |u_jj| over U's diagonal (as BandLU::pivot_ratio).
  double pivot_ratio() const;
  // max|L| max|U| / max|A| of the last factorisation (as far as it went).
  double growth() const { return growth_; }
  // Gives the band's memory back (after a refusal, before the caller's LU with row
  // interchanges takes its own); the factor is then empty.
  void release();

 private:
  bool panel(int a, int b);
  void update_columns(int k0, int k1, std::pair<int, int> c, std::span<const std::pair<int, int>> rows, double& umax);
  void panel_maxima(int k0, int k1, double& lmax, double& umax) const;
  double& at(int i, int j) const {
    return ab_[static_cast<std::size_t>(j) * static_cast<std::size_t>(ld_) + static_cast<std::size_t>(ku_ + i - j)];
  }

  int n_ = 0, kl_ = 0, ku_ = 0, ld_ = 1;
  BandStorage storage_;
  double* ab_ = nullptr;         // A(i, j) at row ku_ + i − j of column j, ld_ rows
  std::vector<int> perm_;        // perm[k]: A's row placed k-th
  std::vector<int> first_, top_; // the envelope
  std::vector<int> last_;        // last_[j]: the last row of L's column j
  double growth_ = 0.0;
  bool lookahead_ = true;
  mutable std::vector<double> y_;
};

}  // namespace mpsfsi
