#include "solid/spring_system.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>

namespace mpsfsi {

SparseMatrixD assemble_spring_matrix(const Bonds& b, std::span<const Lame> lame,
                                     std::span<const std::uint8_t> dr_zero) {
  const int n = static_cast<int>(b.size());
  using T = Eigen::Triplet<double, int>;
  std::vector<T> tl, td, tc;
  tl.reserve(b.bond_count() * 4);
  td.reserve(b.bond_count() * 4);
  tc.reserve(b.bond_count() * 4);
  const double c0 = kDim / b.n0;
  for (int i = 0; i < n; ++i) {
    double diag_l = 0.0;
    double di_x = 0.0, di_y = 0.0, ci_x = 0.0, ci_y = 0.0;
    for (std::size_t e = b.offset[i]; e < b.offset[i + 1]; ++e) {
      if (!b.alive[e]) continue;
      const int j = static_cast<int>(b.j[e]);
      const Vec2 t = b.t[e], s = perp(t);
      // Eq. (14)/(18): 2μ_ij (u_j − u_i)/r² · 2d/n0 · w; A holds −L0.
      const double kl = (lame[i].mu + lame[j].mu) * 2.0 * c0 * b.w[e] / (b.r[e] * b.r[e]);
      tl.emplace_back(2 * i, 2 * j, -kl);
      tl.emplace_back(2 * i + 1, 2 * j + 1, -kl);
      diag_l += kl;
      // Eq. (15)/(16) with n0: (u_j − u_i)·t / r · d/n0 · w.
      const double c = c0 * b.w[e] / b.r[e];
      td.emplace_back(i, 2 * j, c * t.x);
      td.emplace_back(i, 2 * j + 1, c * t.y);
      tc.emplace_back(i, 2 * j, c * s.x);
      tc.emplace_back(i, 2 * j + 1, c * s.y);
      di_x -= c * t.x; di_y -= c * t.y;
      ci_x -= c * s.x; ci_y -= c * s.y;
    }
    tl.emplace_back(2 * i, 2 * i, diag_l);
    tl.emplace_back(2 * i + 1, 2 * i + 1, diag_l);
    td.emplace_back(i, 2 * i, di_x);
    td.emplace_back(i, 2 * i + 1, di_y);
    tc.emplace_back(i, 2 * i, ci_x);
    tc.emplace_back(i, 2 * i + 1, ci_y);
  }
  SparseMatrixD L(2 * n, 2 * n), Div(n, 2 * n), Curl(n, 2 * n);
  L.setFromTriplets(tl.begin(), tl.end());
  Div.setFromTriplets(td.begin(), td.end());
  Curl.setFromTriplets(tc.begin(), tc.end());
  Eigen::VectorXd ld(n), md(n);
  for (int i = 0; i < n; ++i) {
    const bool zero = (!dr_zero.empty() && dr_zero[i]) || !(b.n[i] > 0.0);
    const double lam = zero ? 0.0 : b.n0 / b.n[i];
    ld[i] = lam * lame[i].lambda;
    md[i] = lam * lame[i].mu;
  }
  SparseMatrixD A = L;
  SparseMatrixD dt = Div.transpose();
  SparseMatrixD ct = Curl.transpose();
  A += SparseMatrixD(dt * ld.asDiagonal() * Div);
  A -= SparseMatrixD(ct * md.asDiagonal() * Curl);
  A.prune(0.0);
  return A;
}

namespace {
// Gives access to CHOLMOD's factor for the reciprocal condition estimate.
struct CholmodLLT : Eigen::CholmodSupernodalLLT<SparseMatrixD> {
  double rcond() { return m_cholmodFactor ? cholmod_rcond(m_cholmodFactor, &cholmod()) : 0.0; }
};
}  // namespace

struct SpringSolver::Impl {
  SparseMatrixD Aff, Afc;
  CholmodLLT llt;
  Eigen::UmfPackLU<SparseMatrixD> lu;
};

SpringSolver::SpringSolver() : impl_(std::make_unique<Impl>()) {
  impl_->llt.cholmod().print = 0;  // failures are reported as exceptions, not on stdout
}
SpringSolver::~SpringSolver() = default;
SpringSolver::SpringSolver(SpringSolver&&) noexcept = default;
SpringSolver& SpringSolver::operator=(SpringSolver&&) noexcept = default;

void SpringSolver::factorize(const SparseMatrixD& A, std::span<const std::uint8_t> fixed,
                             std::span<const double> shift, LinearSolver solver) {
  const auto t0 = std::chrono::steady_clock::now();
  const int nd = static_cast<int>(A.rows());
  free_.clear();
  fixed_.clear();
  std::vector<int> map(nd, -1), cmap(nd, -1);
  for (int d = 0; d < nd; ++d) {
    if (fixed[d]) { cmap[d] = static_cast<int>(fixed_.size()); fixed_.push_back(d); }
    else { map[d] = static_cast<int>(free_.size()); free_.push_back(d); }
  }
  using T = Eigen::Triplet<double, int>;
  std::vector<T> tf, tc;
  tf.reserve(A.nonZeros());
  for (int c = 0; c < nd; ++c)
    for (SparseMatrixD::InnerIterator it(A, c); it; ++it) {
      const int r = static_cast<int>(it.row());
      if (map[r] < 0) continue;
      if (map[c] >= 0) tf.emplace_back(map[r], map[c], it.value());
      else tc.emplace_back(map[r], cmap[c], it.value());
    }
  const int nf = static_cast<int>(free_.size());
  if (!shift.empty())
    for (int k = 0; k < nf; ++k) tf.emplace_back(k, k, shift[free_[k]]);
  impl_->Aff.resize(nf, nf);
  impl_->Aff.setFromTriplets(tf.begin(), tf.end());
  impl_->Afc.resize(nf, static_cast<int>(fixed_.size()));
  impl_->Afc.setFromTriplets(tc.begin(), tc.end());
  used_ = solver;
  bool ok = false;
  if (solver == LinearSolver::cholmod) {
    impl_->llt.compute(impl_->Aff);
    ok = impl_->llt.info() == Eigen::Success;
    if (ok) {
      // A singular positive semi-definite matrix (a free rigid-body mode) may factorise
      // with tiny pivots: CHOLMOD's estimate (min/max diagonal of L)² exposes it. A well
      // posed 1e5-particle solid stays far above 1e-14.
      if (!(impl_->llt.rcond() > 1e-14)) {
        factor_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        throw std::runtime_error(
            "the solid's stiffness matrix is singular: some part of the solid can move as a rigid "
            "body (add a fixed boundary, or constrain the free rotation)");
      }
    }
    // A is symmetric positive semi-definite by construction (spring_system.hpp), so a
    // failed Cholesky means a singular matrix: ok stays false and the error below is thrown.
  }
  if (solver == LinearSolver::umfpack) {
    impl_->lu.compute(impl_->Aff);
    ok = impl_->lu.info() == Eigen::Success;
    if (ok && nf > 0) {
      // Condition estimate: κ >= |x| |A| / |b| for A x = b; a rigid-body mode makes it huge.
      const Eigen::VectorXd bb = Eigen::VectorXd::Ones(nf);
      const Eigen::VectorXd x = impl_->lu.solve(bb);
      double anorm = 0.0;
      for (int c = 0; c < nf; ++c)
        for (SparseMatrixD::InnerIterator it(impl_->Aff, c); it; ++it) anorm = std::max(anorm, std::abs(it.value()));
      const double kappa = x.lpNorm<Eigen::Infinity>() * anorm * 30.0;
      if (!std::isfinite(kappa) || kappa > 1e13) ok = false;
    }
  }
  factor_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!ok)
    throw std::runtime_error(
        "the solid's stiffness matrix is singular: some part of the solid can move as a rigid body "
        "(add a fixed boundary, or constrain the free rotation)");
}

void SpringSolver::solve(std::span<const double> b, std::span<const double> u_fixed,
                         std::span<double> u) const {
  const int nf = static_cast<int>(free_.size());
  Eigen::VectorXd rhs(nf), uc(static_cast<int>(fixed_.size()));
  for (int k = 0; k < nf; ++k) rhs[k] = b[free_[k]];
  for (std::size_t k = 0; k < fixed_.size(); ++k) uc[static_cast<int>(k)] = u_fixed[fixed_[k]];
  if (uc.size() > 0) rhs -= impl_->Afc * uc;
  Eigen::VectorXd x = used_ == LinearSolver::cholmod ? Eigen::VectorXd(impl_->llt.solve(rhs))
                                                     : Eigen::VectorXd(impl_->lu.solve(rhs));
  for (int k = 0; k < nf; ++k) u[free_[k]] = x[k];
  for (std::size_t k = 0; k < fixed_.size(); ++k) u[fixed_[k]] = u_fixed[fixed_[k]];
}

}  // namespace mpsfsi
