// The assembled static system of Eq. (17), with D and R eliminated.
//
// Writing Eq. (15)-(16) as D = Λ Div0 u and R = Λ Curl0 u (Div0, Curl0: the same sums
// normalised by n^0; Λ = diag(n^0/n_i)), the gradient model of the D term in Eq. (17)
// (Eq. 12 summed with 2d/n^0) is exactly −Div0ᵀ and that of the R term −Curl0ᵀ, because
// the bonds are symmetric and t_ji = −t_ij, s_ji = −s_ij. Eq. (17) is therefore
//     A u = f,   A = −L0(2μ) + Div0ᵀ diag(λ n^0/n_i) Div0 − Curl0ᵀ diag(μ n^0/n_i) Curl0,
// with L0 the spring (Laplacian) sum of Eq. (14)/(18) and f the external force per unit
// volume. A is symmetric (equal particle volumes): the paper's model is a symmetric
// spring network. Unknowns: (u_x, u_y) per solid particle, interleaved (dof 2k, 2k+1).
// Fixed dofs (Eq. 24 / prescribed functions such as Eq. 31) are eliminated; A_ff is
// factorised once (CHOLMOD supernodal Cholesky, or UMFPACK LU as fallback or on request;
// either as a dense band, solid/band_factor.hpp and solid/envelope_lu.hpp, when the sweep
// makes A_ff a narrow band)
// and every new load costs one back-substitution.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Sparse>

#include "solid/bonds.hpp"
#include "solid/lame.hpp"

namespace mpsfsi {

enum class LinearSolver { cholmod, umfpack };

using SparseMatrixD = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

// Builds A (2N x 2N) of the comment above. dr_zero[k] != 0 forces D_k = R_k = 0
// (the paper's Eq. 24 read literally for fixed particles); may be empty.
SparseMatrixD assemble_spring_matrix(const Bonds& bonds, std::span<const Lame> lame,
                                     std::span<const std::uint8_t> dr_zero);

class SpringSolver {
 public:
  SpringSolver();
  ~SpringSolver();
  SpringSolver(SpringSolver&&) noexcept;
  SpringSolver& operator=(SpringSolver&&) noexcept;

  // Factorises (A + diag(shift))_ff, the rows and columns of the dofs with fixed[d] == 0
  // (shift: one entry per dof, or empty for none). x: the particles' positions (dofs 2k,
  // 2k+1 belong to particle k), for the choice of the fill-reducing ordering
  // (solid/fill_ordering.hpp); empty: the solver's own. Throws std::runtime_error if the
  // matrix is singular (a free rigid-body mode).
  void factorize(const SparseMatrixD& A, std::span<const std::uint8_t> fixed,
                 std::span<const double> shift, LinearSolver solver, std::span<const Vec2> x = {});
  // Solves (A + diag(shift)) u = b for the free dofs, with u[d] = u_fixed[d] on fixed dofs.
  // b and u_fixed have 2N entries; u is written in full.
  void solve(std::span<const double> b, std::span<const double> u_fixed, std::span<double> u) const;
  LinearSolver used() const { return used_; }
  std::size_t free_dofs() const { return free_.size(); }
  double factor_seconds() const { return factor_seconds_; }
  // The ordering of the last factorisation: "sweep", "sweep, band Cholesky", "sweep, band
  // LU" (the sweep's band factorised densely, solid/band_factor.hpp, in place of CHOLMOD or
  // UMFPACK), "sweep, envelope LU" (the same without row interchanges, on the envelope,
  // solid/envelope_lu.hpp), or "auto" (the solver's own).
  const char* ordering() const { return ordering_; }
  // Whether a narrow sweep's band or envelope may be factorised densely (default true);
  // false keeps CHOLMOD and UMFPACK.
  void allow_band(bool on) { band_ = on; }
  // Whether the LU may first be tried without row interchanges on the envelope (default
  // true); false goes straight to the band LU with partial pivoting.
  void allow_envelope(bool on) { envelope_ = on; }
  // Whether the envelope LU may use its lookahead on the OpenMP threads (default true);
  // false factorises the panels in sequence, with the BLAS's own threads in each call.
  void allow_lookahead(bool on) { lookahead_ = on; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<int> free_;   // free dof -> full dof
  std::vector<int> fixed_;  // fixed dof list
  LinearSolver used_ = LinearSolver::cholmod;
  double factor_seconds_ = 0.0;
  const char* ordering_ = "auto";
  bool band_ = true;
  bool envelope_ = true;
  bool lookahead_ = true;
};

}  // namespace mpsfsi
