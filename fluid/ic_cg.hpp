// Conjugate gradient with a zero-fill incomplete Cholesky preconditioner,
// IC(0), on the CSR arrays of a PpeSystem (fluid/ppe_solver.hpp). Written for
// the PPE: the factor keeps the sparsity of the lower triangle of A and is
// built row by row in O(nnz * row length) (a few ms at 20 000 rows, where
// Eigen's IncompleteCholesky took most of the step); the matrix-vector
// product runs in parallel (OpenMP), the triangular solves and vector
// updates are serial.
#pragma once

#include <cstdint>
#include <vector>

#include "fluid/ppe_solver.hpp"

namespace mpsfsi {

class Ic0Factor {
 public:
  // Builds L with L L^T ~ A on the pattern of A's lower triangle. A must be
  // symmetric with sorted rows that hold their diagonal. If a pivot is not
  // positive (A not an M-matrix), the factor is rebuilt with the diagonal
  // scaled by (1 + shift), shift = 1e-3, 1e-2, ... (Manteuffel). Returns false
  // if that fails too.
  bool compute(const PpeSystem& a);
  // z = (L L^T)^{-1} r.
  void apply(const std::vector<double>& r, std::vector<double>& z) const;
  double shift() const { return shift_; }
  // The triangular sweeps of apply() read L in double (default) or rounded to
  // single precision (kept to measure the difference: bench_fluid_ppe's
  // cg_ic_float; see ic_cg.cpp). Set before compute().
  void set_single_precision(bool on) { single_ = on; }

 private:
  bool factor(const PpeSystem& a, double shift);
  std::vector<std::int64_t> start_;  // row starts of L (strictly lower part + diagonal last)
  std::vector<std::int32_t> col_;
  std::vector<double> val_;   // L (double); after compute() the diagonal slots hold 1/L_ii
  std::vector<float> fval_;   // the same rounded to float (set_single_precision(true))
  double shift_ = 0.0;
  bool single_ = false;
};

// Preconditioned CG on A x = b (x: initial guess in, solution out), stopping
// at |b - A x| <= tol |b| (true residual re-checked at exit) or max_it.
PpeSolveInfo ic0_cg_solve(const PpeSystem& a, const Ic0Factor& m, std::vector<double>& x, double tol, int max_it);

}  // namespace mpsfsi
