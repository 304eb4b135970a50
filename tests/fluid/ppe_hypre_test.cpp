// The hypre BoomerAMG PPE solver (fluid/ppe_hypre.hpp) on a system with a
// known solution, and the warm start.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fluid/ppe_hypre.hpp"
#include "fluid/ppe_solver.hpp"

namespace mpsfsi {
namespace {

// 5-point Dirichlet Laplacian on an m x m grid (4 on the diagonal, -1 off),
// with b = A x* for x*_ij = sin(3 i/m + 1) cos(2 j/m) + 0.5.
PpeSystem grid_system(int m, std::vector<double>& exact) {
  PpeSystem s;
  const int n = m * m;
  exact.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i)
      exact[static_cast<std::size_t>(j * m + i)] = std::sin(3.0 * i / m + 1.0) * std::cos(2.0 * j / m) + 0.5;
  s.row_start = {0};
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      double b = 0.0;
      auto add = [&](int c, double v) {
        s.column.push_back(c);
        s.value.push_back(v);
        b += v * exact[static_cast<std::size_t>(c)];
      };
      const int r = j * m + i;
      if (j > 0) add(r - m, -1.0);
      if (i > 0) add(r - 1, -1.0);
      add(r, 4.0);
      if (i < m - 1) add(r + 1, -1.0);
      if (j < m - 1) add(r + m, -1.0);
      s.row_start.push_back(static_cast<std::int64_t>(s.column.size()));
      s.rhs.push_back(b);
    }
  return s;
}

TEST(PpeHypre, NameListedExactlyWhenBuiltIn) {
  const auto names = ppe_solver_names();
  const bool listed = std::find(names.begin(), names.end(), "amg_hypre") != names.end();
  EXPECT_EQ(listed, hypre_ppe_available());
}

TEST(PpeHypre, SolvesAGridLaplacianToTheTolerance) {
  if (!hypre_ppe_available()) GTEST_SKIP() << "built without hypre (libhypre-dev not found by CMake)";
  std::vector<double> exact;
  const PpeSystem sys = grid_system(60, exact);
  auto s = make_ppe_solver("amg_hypre", 1e-10, 200);
  std::vector<double> x(sys.rows(), 0.0);
  const PpeSolveInfo info = s->solve(sys, x);
  EXPECT_TRUE(info.converged);
  EXPECT_LE(info.residual, 1e-10 * 1.0001);
  // AMG-preconditioned CG on a 3600-point Poisson problem: O(10) iterations;
  // 40 would mean the V-cycle does not work as a preconditioner (Jacobi CG
  // needs ~150 here).
  EXPECT_LT(info.iterations, 40);
  double err = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) err = std::max(err, std::abs(x[i] - exact[i]));
  // Relative residual 1e-10 and cond(A) ~ 1.5e3 (m = 60): error bound ~2e-7
  // relative to max|x*| ~ 1.5; 1e-6 leaves margin.
  EXPECT_LT(err, 1e-6);
  // Warm start from the solution: the tolerance is met before any iteration.
  const PpeSolveInfo warm = s->solve(sys, x);
  EXPECT_TRUE(warm.converged);
  EXPECT_LE(warm.iterations, 1);
}

}  // namespace
}  // namespace mpsfsi
