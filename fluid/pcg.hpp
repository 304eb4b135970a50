// Preconditioned conjugate gradient on the CSR arrays of a PpeSystem
// (fluid/ppe_solver.hpp), shared by the PPE solvers that bring their own
// preconditioner: IC(0) (fluid/ic_cg.hpp) and the BoomerAMG hierarchy run by
// our own V-cycle (fluid/amg_hierarchy.hpp, fluid/ppe_hypre.cpp).
#pragma once

#include <functional>
#include <vector>

#include "fluid/ppe_solver.hpp"

namespace mpsfsi {

// z = M^{-1} r for a symmetric positive definite M (z has r's size on entry).
using PpePreconditioner = std::function<void(const std::vector<double>& r, std::vector<double>& z)>;

// y = A x, rows in parallel (OpenMP); on the matrix stored once for a system
// that is PpeSystem::upper_only.
void ppe_spmv(const PpeSystem& a, const std::vector<double>& x, std::vector<double>& y);

// PCG on A x = b (x: initial guess in, solution out), stopping at
// |b - A x|_2 <= tol |b|_2 or after max_it iterations. The recursive residual
// drifts from the true one, so CG is restarted from the current x (at most 4
// times) until the true residual meets the tolerance; info.residual is the
// true relative residual at exit. The products use the matrix stored once
// (a.upper, fluid/symmetric_csr.hpp) when a is upper_only.
PpeSolveInfo pcg_solve(const PpeSystem& a, const PpePreconditioner& m, std::vector<double>& x, double tol, int max_it);

}  // namespace mpsfsi
