#include "fluid/ppe_solver.hpp"

#include "fluid/ic_cg.hpp"
#include "fluid/ppe_hypre.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

namespace mpsfsi {

namespace {

using SpMat = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

// The Eigen, CHOLMOD and IC(0) solvers read rows in column order.
void require_sorted_columns(const PpeSystem& s, const std::string& solver) {
  if (s.upper_only)
    throw std::invalid_argument(solver + ": the PPE matrix is stored once (upper triangle), not in rows; assemble "
                                "the system with upper_from_rows above its size (the solver's "
                                "upper_triangle_from_rows())");
  if (!s.columns_sorted)
    throw std::invalid_argument(solver + ": the PPE rows are not sorted by column; assemble the system with "
                                "sort_columns = true (the solver's needs_sorted_columns())");
}

// Copies the CSR into an Eigen matrix (Eigen needs int offsets; the copy is
// cheap next to the solve and keeps PpeSystem independent of Eigen).
SpMat to_eigen(const PpeSystem& s) {
  const auto n = static_cast<Eigen::Index>(s.rows());
  SpMat a(n, n);
  a.resizeNonZeros(static_cast<Eigen::Index>(s.value.size()));
  int* outer = a.outerIndexPtr();
  for (std::size_t i = 0; i <= s.rows(); ++i) outer[i] = static_cast<int>(s.row_start[i]);
  std::copy(s.column.begin(), s.column.end(), a.innerIndexPtr());
  std::copy(s.value.begin(), s.value.end(), a.valuePtr());
  return a;
}

double relative_residual(const SpMat& a, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
  const double nb = b.norm();
  const double nr = (b - a * x).norm();
  return nb > 0.0 ? nr / nb : nr;
}


// Eigen's CG stops on its recursive residual, which drifts from the true one:
// restarted from the current x (at most 4 times, within max_it in all) until
// the true relative residual meets tol, as ic0_cg_solve does.
template <class Cg>
void solve_with_restarts(Cg& cg, const SpMat& a, const Eigen::Map<const Eigen::VectorXd>& b,
                         Eigen::Map<Eigen::VectorXd>& xv, double tol, int max_it, PpeSolveInfo& info) {
  info.iterations = 0;
  for (int restart = 0; restart < 5; ++restart) {
    cg.setMaxIterations(std::max(1, max_it - info.iterations));
    Eigen::VectorXd guess = xv;
    xv = cg.solveWithGuess(b, guess);
    info.iterations += static_cast<int>(cg.iterations());
    info.residual = relative_residual(a, xv, b);
    info.converged = std::isfinite(info.residual) && info.residual <= tol * 1.0001;
    if (info.converged || !std::isfinite(info.residual) || info.iterations >= max_it || cg.iterations() == 0) break;
  }
}

template <class Precond>
class CgSolver final : public PpeSolver {
 public:
  CgSolver(std::string name, double tol, int max_it) : name_(std::move(name)), tol_(tol), max_it_(max_it) {}
  std::string name() const override { return name_; }
  PpeSolveInfo solve(const PpeSystem& sys, std::vector<double>& x) override {
    PpeSolveInfo info;
    const auto n = static_cast<Eigen::Index>(sys.rows());
    if (n == 0) { info.converged = true; return info; }
    require_sorted_columns(sys, name_);
    SpMat a = to_eigen(sys);
    Eigen::Map<const Eigen::VectorXd> b(sys.rhs.data(), n);
    Eigen::Map<Eigen::VectorXd> xv(x.data(), n);
    Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, Precond> cg;
    cg.setTolerance(tol_);
    cg.setMaxIterations(max_it_);
    cg.compute(a);
    if (cg.info() != Eigen::Success) return info;  // preconditioner failed: not converged
    solve_with_restarts(cg, a, b, xv, tol_, max_it_, info);
    return info;
  }

 private:
  std::string name_;
  double tol_;
  int max_it_;
};

// CG + IC(0) on the CSR arrays directly (fluid/ic_cg.hpp). The factor is
// rebuilt every solve: measured on bench_fluid_dam_break (20 000 rows, 1
// thread) 9 ms against 62 ms for the 62 CG iterations; the pattern changes
// every step there (particles move), so a kept factor would not fit.
class CgIcSolver final : public PpeSolver {
 public:
  CgIcSolver(double tol, int max_it) : tol_(tol), max_it_(max_it) {}
  std::string name() const override { return "cg_ic"; }
  PpeSolveInfo solve(const PpeSystem& sys, std::vector<double>& x) override {
    PpeSolveInfo info;
    if (sys.rows() == 0) { info.converged = true; return info; }
    require_sorted_columns(sys, name());
    if (!factor_.compute(sys)) return info;  // not SPD even with a shift: not converged
    return ic0_cg_solve(sys, factor_, x, tol_, max_it_);
  }

 private:
  double tol_;
  int max_it_;
  Ic0Factor factor_;
};

// The former cg_ic: Eigen CG + Eigen IncompleteCholesky (serial factor,
// rebuilt every solve), kept for comparison in bench_fluid_dam_break.
class CgIcEigenSolver final : public PpeSolver {
 public:
  CgIcEigenSolver(double tol, int max_it) : tol_(tol), max_it_(max_it) {}
  std::string name() const override { return "cg_ic_eigen"; }
  PpeSolveInfo solve(const PpeSystem& sys, std::vector<double>& x) override {
    PpeSolveInfo info;
    const auto n = static_cast<Eigen::Index>(sys.rows());
    if (n == 0) { info.converged = true; return info; }
    require_sorted_columns(sys, name());
    SpMat ar = to_eigen(sys);
    Eigen::Map<const Eigen::VectorXd> b(sys.rhs.data(), n);
    Eigen::Map<Eigen::VectorXd> xv(x.data(), n);
    // Row-major with both triangles: Eigen runs the CG's matrix-vector
    // products in parallel (OpenMP); the incomplete Cholesky factor is built
    // from the lower triangle (serial).
    Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper,
                             Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::NaturalOrdering<int>>>
        cg;
    cg.setTolerance(tol_);
    cg.setMaxIterations(max_it_);
    cg.compute(ar);
    if (cg.info() != Eigen::Success) return info;
    solve_with_restarts(cg, ar, b, xv, tol_, max_it_, info);
    return info;
  }

 private:
  double tol_;
  int max_it_;
};

class CholmodSolver final : public PpeSolver {
 public:
  std::string name() const override { return "cholmod"; }
  PpeSolveInfo solve(const PpeSystem& sys, std::vector<double>& x) override {
    using ColMat = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
    PpeSolveInfo info;
    const auto n = static_cast<Eigen::Index>(sys.rows());
    if (n == 0) { info.converged = true; return info; }
    require_sorted_columns(sys, name());
    SpMat ar = to_eigen(sys);
    ColMat a = ar;  // CHOLMOD takes the lower triangle of a column-major matrix
    Eigen::CholmodSupernodalLLT<ColMat, Eigen::Lower> llt;
    llt.compute(a);
    if (llt.info() != Eigen::Success) return info;
    Eigen::Map<const Eigen::VectorXd> b(sys.rhs.data(), n);
    Eigen::Map<Eigen::VectorXd> xv(x.data(), n);
    xv = llt.solve(b);
    info.residual = relative_residual(ar, xv, b);
    // A direct solve is exact to rounding: converged unless it broke down.
    info.converged = std::isfinite(info.residual) && info.residual < 1e-6;
    return info;
  }
};

// Issue 5: a solve that ends above its tolerance stops the run. The message
// names what the user can change (scene keys of physics.fluid).
class ThrowOnFailure final : public PpeSolver {
 public:
  ThrowOnFailure(std::unique_ptr<PpeSolver> inner, double tol, int max_it)
      : inner_(std::move(inner)), tol_(tol), max_it_(max_it) {}
  std::string name() const override { return inner_->name(); }
  bool needs_sorted_columns() const override { return inner_->needs_sorted_columns(); }
  std::size_t upper_triangle_from_rows() const override { return inner_->upper_triangle_from_rows(); }
  void save_state(StateWriter& out) const override { inner_->save_state(out); }
  void load_state(StateReader& in) override { inner_->load_state(in); }
  PpeSolveInfo solve(const PpeSystem& sys, std::vector<double>& x) override {
    const PpeSolveInfo info = inner_->solve(sys, x);
    if (info.converged) return info;
    char res[64], tol[32];
    std::snprintf(res, sizeof res, "%.3e", info.residual);
    std::snprintf(tol, sizeof tol, "%.3e", tol_);
    const std::string reached = std::string("relative residual ") + res + " after " +
                                std::to_string(info.iterations) + " iterations (max_iterations " +
                                std::to_string(max_it_) + ") is above the tolerance " + tol;
    // Stopped before max_iterations with a finite residual: the solver can make it no
    // smaller (a direct solve's rounding, or a Krylov residual stalled at rounding after
    // its restarts), so more iterations would not help.
    const std::string what =
        !std::isfinite(info.residual)
            ? "the residual is not finite (the solve broke down); reduce time.dt or check for particles "
              "that overlap"
        : info.iterations < max_it_
            ? reached + "; the residual no longer falls (rounding: this system reaches about " + res +
                  " in double precision), so loosen physics.fluid.tolerance (the cases use 1e-8)"
            : reached + "; raise physics.fluid.max_iterations, loosen physics.fluid.tolerance or use a smaller "
                        "time.dt";
    throw std::runtime_error("fluid: the pressure Poisson solve (solver '" + inner_->name() + "', " +
                             std::to_string(sys.rows()) + " unknowns) did not converge: " + what);
  }

 private:
  std::unique_ptr<PpeSolver> inner_;
  double tol_;
  int max_it_;
};

std::unique_ptr<PpeSolver> make_plain_solver(const std::string& name, double tolerance, int max_iterations,
                                             int amg_setup_every, AmgCycle amg_cycle) {
  if (name == "cg_ic") return std::make_unique<CgIcSolver>(tolerance, max_iterations);
  if (name == "cg_diag")
    return std::make_unique<CgSolver<Eigen::DiagonalPreconditioner<double>>>("cg_diag", tolerance,
                                                                              max_iterations);
  if (name == "cholmod") return std::make_unique<CholmodSolver>();
  if (name == "cg_ic_eigen") return std::make_unique<CgIcEigenSolver>(tolerance, max_iterations);
  if (name == "amg_hypre" && hypre_ppe_available())
    return make_hypre_ppe_solver(tolerance, max_iterations, amg_setup_every, amg_cycle);
  throw std::invalid_argument("unknown PPE solver '" + name + "'");
}

}  // namespace

std::vector<std::string> ppe_solver_names() {
  std::vector<std::string> names{"cg_ic", "cg_diag", "cholmod", "cg_ic_eigen"};
  if (hypre_ppe_available()) names.emplace_back("amg_hypre");
  return names;
}

std::unique_ptr<PpeSolver> make_ppe_solver(const std::string& name, double tolerance, int max_iterations,
                                           PpeFailure on_failure, int amg_setup_every, AmgCycle amg_cycle) {
  auto s = make_plain_solver(name, tolerance, max_iterations, amg_setup_every, amg_cycle);
  if (on_failure == PpeFailure::report) return s;
  return std::make_unique<ThrowOnFailure>(std::move(s), tolerance, max_iterations);
}

}  // namespace mpsfsi
