// AmgHierarchy: an algebraic multigrid hierarchy (coarse operators and
// interpolations, built elsewhere: BoomerAMG's setup in fluid/ppe_hypre.cpp)
// and our own V-cycle on it, each pass in parallel (OpenMP) when it is large
// enough to pay for a parallel region.
// Debian's hypre is built without OpenMP, so its own V-cycle runs on one
// thread; the cycle here runs the same hierarchy on all of them (issue 4,
// speed). Used as the preconditioner of pcg_solve (fluid/pcg.hpp).
//
// Levels 0 .. L-1. Level 0 is the system's own matrix, passed to each call (a
// kept hierarchy then preconditions a changed fine matrix, as BoomerAMG's
// solve does with the matrix it is given). For l < L-1, P_l interpolates from
// level l+1 to level l (rows: level l) and A_{l+1} ~ P_l^T A_l P_l. One cycle,
// z = M^{-1} r with zero initial guess:
//   down, l = 0 .. L-2:  x_l = D_l^{-1} b_l                (one l1-Jacobi sweep)
//                        b_{l+1} = P_l^T (b_l - A_l x_l)
//   coarsest:            x_{L-1} = A_{L-1}^{-1} b_{L-1}   (dense Cholesky)
//   up, l = L-2 .. 0:    x_l += P_l x_{l+1}
//                        x_l += D_l^{-1} (b_l - A_l x_l)  (one l1-Jacobi sweep)
// with b_0 = r and D_l = diag(sum_j |a_ij|) / omega: l1-Jacobi (Kolev &
// Vassilevski) with a relaxation weight omega. By Gershgorin every
// eigenvalue of diag(sum_j |a_ij|)^{-1} A_l lies in (0, 1] for SPD A_l, so the
// sweep is convergent in the A_l-norm for any 0 < omega < 2 (omega = 1 is
// the unweighted l1-Jacobi, for a Laplacian row Jacobi damped by 1/2). Pre-
// and post-smoother are the same symmetric operator, so M is symmetric
// positive definite, as CG needs.
//
// With AmgCycle::additive_fine (fluid/amg_cycle.hpp) the finest level is
// additive instead: b_1 = P_0^T r, levels 1 .. L-1 as above, then
//   z = D_0^{-1} r + P_0 x_1,
// which never reads the fine matrix (the sum of two symmetric positive
// definite parts, the second semidefinite, hence SPD as well).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "fluid/amg_cycle.hpp"
#include "fluid/ppe_solver.hpp"

namespace mpsfsi {

// The l1-Jacobi weight of amg_hypre's cycle (fluid/ppe_hypre.cpp). For the
// MPS Laplacian a row's l1 norm is twice its diagonal, so 1.6 is Jacobi
// damped by 0.8, the classic weight for a 2D Laplacian. Measured (session 6,
// bench_fluid_dam_break 100 40 amg_hypre 1e-8 warm 10, 24 444 particles):
// PCG iterations per step 14.0 at 1.0, 11.4 at 1.5, 10.6 at 1.6 to 1.9; the
// same weight on the fine and the coarse levels is best (fine only: 11.9,
// coarse only: 13.8).
inline constexpr double kAmgRelaxWeight = 1.6;

// A rectangular sparse matrix in compressed rows (columns in any order).
struct AmgCsr {
  std::size_t rows = 0, cols = 0;
  std::vector<std::int32_t> start{0};  // rows + 1
  std::vector<std::int32_t> column;
  std::vector<double> value;
};

class AmgHierarchy {
 public:
  // relax_weight: omega of the l1-Jacobi sweeps, in (0, 2) (else
  // std::invalid_argument). amg_hypre uses kAmgRelaxWeight.
  explicit AmgHierarchy(double relax_weight = 1.0, AmgCycle cycle = AmgCycle::v);
  double relax_weight() const { return omega_; }
  AmgCycle cycle() const { return cycle_; }
  // coarse[k] = A_{k+1}, interpolation[k] = P_k (k = 0 .. L-2); both empty
  // for a single-level hierarchy (then the fine matrix is solved densely,
  // meant for tiny systems only). Checks the sizes (std::invalid_argument),
  // forms P^T and the l1 norms, and factorises the coarsest operator
  // (std::runtime_error if it is not positive definite).
  void set(std::vector<AmgCsr> coarse, std::vector<AmgCsr> interpolation, std::size_t fine_rows);
  std::size_t levels() const { return interpolation_.size() + 1; }
  // What set() was given (A_1 .. A_{L-1}, P_0 .. P_{L-2}): set() with these
  // and fine_rows() rebuilds the same hierarchy, bit for bit (a checkpoint,
  // fluid/amg_state.hpp).
  const std::vector<AmgCsr>& coarse() const { return coarse_; }
  const std::vector<AmgCsr>& interpolation() const { return interpolation_; }
  std::size_t fine_rows() const { return fine_rows_; }
  bool empty() const { return fine_rows_ == 0; }

  // Prepares the cycle for this fine matrix: its l1 norms, and for a
  // single-level hierarchy its dense factor. When a0.upper holds a0's
  // matrix (PpeSystem::upper), the fine level's products use it. Without a map, a0 has
  // fine_rows() rows. With a map, row i of a0 is row map[i] of the level the
  // hierarchy was built for (map increasing, entries < fine_rows()): the
  // hierarchy kept from an earlier system in a larger numbering (a PPE in
  // the particle numbering, whose rows come and go with the free surface)
  // serves a system of a subset of those rows; the missing rows are left
  // out of the cycle (their residual counts as zero when restricted).
  void set_fine(const PpeSystem& a0, std::span<const std::int32_t> map = {});
  // z = M^{-1} r, one cycle of cycle() (set_fine first, with the same a0;
  // r of a0.rows() entries, z resized to it).
  void apply(const PpeSystem& a0, const std::vector<double>& r, std::vector<double>& z) const;

 private:
  void apply_additive_fine(const PpeSystem& a0, const std::vector<double>& r, std::vector<double>& z) const;
  void coarse_cycle(std::size_t from, const PpeSystem& a0) const;
  void residual_of(std::size_t level, const PpeSystem& a0, const double* b, const double* x, double* res) const;
  void fine_residual(const PpeSystem& a0, const double* b, const double* x, double* res,
                     const std::int32_t* out_map = nullptr) const;
  void smooth_down(std::size_t level, const PpeSystem& a0, const double* b) const;
  void smooth_up(std::size_t level, const PpeSystem& a0, const double* b, double* out) const;
  void solve_coarsest() const;

  double omega_ = 1.0;
  AmgCycle cycle_ = AmgCycle::v;
  std::size_t fine_rows_ = 0;
  std::vector<std::int32_t> map_;      // set_fine's map (empty: identity)
  std::vector<AmgCsr> coarse_;         // A_1 .. A_{L-1}
  std::vector<AmgCsr> interpolation_;  // P_0 .. P_{L-2}
  std::vector<AmgCsr> restriction_;    // P_0^T .. P_{L-2}^T
  std::vector<std::vector<double>> inv_l1_;  // omega / sum_j |a_ij| per level
  std::vector<double> dense_;          // Cholesky factor of the coarsest operator (row-major lower)
  std::size_t dense_n_ = 0;
  // Work vectors per level: right-hand side, iterate, residual (level 0's
  // right-hand side and result are apply()'s r and z).
  mutable std::vector<std::vector<double>> b_, x_, res_;
  mutable std::vector<double> res_mapped_;  // level 0's residual in the hierarchy's numbering (map only; zero elsewhere)
  mutable std::vector<double> ax_;          // A_0 x, for the residuals of an a0 stored once (PpeSystem::upper_only)
};

}  // namespace mpsfsi
