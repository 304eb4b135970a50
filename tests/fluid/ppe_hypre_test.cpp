// The hypre BoomerAMG PPE solver (fluid/ppe_hypre.hpp) on a system with a
// known solution, and the warm start.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "common/kernel.hpp"
#include "fluid/mps_kernels.hpp"
#include "fluid/ppe_hypre.hpp"
#include "fluid/ppe_solver.hpp"
#include "tests/fluid/case_runner.hpp"
#include "tests/fluid/fluid_test_util.hpp"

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
  // Through make_ppe_solver's throw-on-failure wrapper, as MpsFluid asks it:
  // amg_hypre takes rows in any order, so MpsFluid skips the sort.
  EXPECT_FALSE(s->needs_sorted_columns());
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

// A sequence of MPS pressure systems that change like successive steps: a
// 30 x 30 lattice whose particles move by up to 0.1 l0 per step and whose
// free-surface set (the top rows, of varying depth, plus scattered particles)
// changes every step. Solved with the hierarchy kept for 4 solves, each
// solution must meet the tolerance and match the direct solve (CHOLMOD), with
// either cycle (fluid/amg_cycle.hpp).
class PpeHypreCycle : public ::testing::TestWithParam<AmgCycle> {};

TEST_P(PpeHypreCycle, KeptHierarchyStillSolvesChangingSystems) {
  if (!hypre_ppe_available()) GTEST_SKIP() << "built without hypre (libhypre-dev not found by CMake)";
  const AmgCycle cycle = GetParam();
  constexpr int nx = 30;
  constexpr double l0 = 0.01;
  auto base = test::lattice(nx, nx, l0);
  const std::size_t np = base.size();
  const auto c = square_lattice_constants(l0, 4.0 * l0);
  std::vector<Role> role(np, Role::fluid);
  for (std::size_t i = 0; i < np; ++i)
    if (i < 2 * nx) role[i] = Role::wall;  // the bottom two rows: wall particles, in the PPE
  auto kept = make_ppe_solver("amg_hypre", 1e-9, 500, PpeFailure::report, 4, cycle);
  auto exact = make_ppe_solver("cholmod", 1e-9, 1);
  int reused = 0;
  for (int step = 0; step < 10; ++step) {
    std::vector<Vec2> pos = base;
    std::vector<std::uint8_t> surface(np, 0);
    std::vector<double> src(np);
    for (std::size_t i = 0; i < np; ++i) {
      const double t = 0.37 * step + 0.011 * static_cast<double>(i);
      if (role[i] == Role::fluid) pos[i] += Vec2{0.1 * l0 * std::sin(7.0 * t), 0.1 * l0 * std::cos(5.0 * t)};
      const int row = static_cast<int>(i) / nx;
      surface[i] = (row >= nx - 1 - step % 3 || (i * 7 + static_cast<std::size_t>(step) * 13) % 97 == 0) ? 1 : 0;
      src[i] = 1000.0 * std::sin(0.3 * row + 0.1 * step);
    }
    auto lap = test::list_for(pos, 4.0 * l0);
    PpeSystem sys;
    std::vector<std::int32_t> unknown;
    // As MpsFluid assembles for amg_hypre: rows in neighbour-list order.
    ASSERT_FALSE(kept->needs_sorted_columns());
    assemble_ppe(lap, role, surface, src, c.n0, c.lambda0, sys, unknown, 1e-3, {}, false);
    PpeSystem sorted;  // for CHOLMOD
    std::vector<std::int32_t> unknown_sorted;
    assemble_ppe(lap, role, surface, src, c.n0, c.lambda0, sorted, unknown_sorted, 1e-3);
    ASSERT_EQ(sys.particles, np);
    ASSERT_EQ(sys.row_particle.size(), sys.rows());
    std::vector<double> x(sys.rows(), 0.0), y(sys.rows(), 0.0);
    const PpeSolveInfo info = kept->solve(sys, x);
    ASSERT_TRUE(info.converged) << "step " << step << ": residual " << info.residual;
    EXPECT_LE(info.residual, 1e-9 * 1.0001);
    // A kept hierarchy may need more iterations than a fresh one, not many
    // more. Measured (session 18): 13-17 with the V-cycle, 25-32 with the
    // additive fine level (no fine-level sweep around the coarse correction,
    // about twice the iterations); twice those would mean it no longer
    // preconditions.
    EXPECT_LT(info.iterations, cycle == AmgCycle::v ? 30 : 60) << "step " << step;
    reused += info.reused_preconditioner ? 1 : 0;
    // Each solve reports its setups: none on a kept hierarchy, one on a fresh
    // one (two when a kept one failed and was rebuilt), each taking time.
    if (info.reused_preconditioner) {
      EXPECT_EQ(info.setups, 0) << "step " << step;
      EXPECT_EQ(info.setup_seconds, 0.0) << "step " << step;
    } else {
      EXPECT_GE(info.setups, 1) << "step " << step;
      EXPECT_GT(info.setup_seconds, 0.0) << "step " << step;
    }
    ASSERT_TRUE(exact->solve(sorted, y).converged);
    double err = 0.0, ref = 0.0;
    for (std::size_t r = 0; r < x.size(); ++r) {
      err = std::max(err, std::abs(x[r] - y[r]));
      ref = std::max(ref, std::abs(y[r]));
    }
    // Relative residual 1e-9 and cond(A) ~ 1e3-1e4: 1e-5 leaves margin.
    EXPECT_LT(err / ref, 1e-5) << "step " << step;
  }
  // Set up at solves 0, 4 and 8 (and again after a kept one failed): the other
  // seven solves ran on a kept hierarchy unless it had to be rebuilt.
  EXPECT_GE(reused, 5);
  // A system of another size (fewer particles) takes a fresh hierarchy.
  std::vector<double> ex;
  const PpeSystem grid = grid_system(20, ex);
  PpeSystem g = grid;
  g.row_particle.resize(g.rows());
  for (std::size_t r = 0; r < g.rows(); ++r) g.row_particle[r] = static_cast<std::int32_t>(r);
  g.particles = g.rows();
  std::vector<double> xg(g.rows(), 0.0);
  const PpeSolveInfo gi = kept->solve(g, xg);
  EXPECT_TRUE(gi.converged);
  EXPECT_FALSE(gi.reused_preconditioner);
  double eg = 0.0;
  for (std::size_t i = 0; i < xg.size(); ++i) eg = std::max(eg, std::abs(xg[i] - ex[i]));
  EXPECT_LT(eg, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Cycles, PpeHypreCycle, ::testing::Values(AmgCycle::v, AmgCycle::additive_fine),
                         [](const ::testing::TestParamInfo<AmgCycle>& p) {
                           return p.param == AmgCycle::v ? std::string("v") : std::string("additive_fine");
                         });

// The fallback: a kept hierarchy built for a very different matrix (a 1D
// chain) does not precondition a 2D grid Laplacian of the same size within the
// iteration limit; the solver must rebuild it and still meet the tolerance.
TEST(PpeHypre, KeptHierarchyThatFailsIsRebuilt) {
  if (!hypre_ppe_available()) GTEST_SKIP() << "built without hypre (libhypre-dev not found by CMake)";
  constexpr int m = 30;
  std::vector<double> exact;
  PpeSystem grid = grid_system(m, exact);
  const std::size_t n = grid.rows();
  PpeSystem chain;
  chain.row_start = {0};
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) { chain.column.push_back(static_cast<std::int32_t>(i - 1)); chain.value.push_back(-1.0); }
    chain.column.push_back(static_cast<std::int32_t>(i));
    chain.value.push_back(4.0);  // diagonally dominant: a few iterations
    if (i + 1 < n) { chain.column.push_back(static_cast<std::int32_t>(i + 1)); chain.value.push_back(-1.0); }
    chain.row_start.push_back(static_cast<std::int64_t>(chain.column.size()));
    chain.rhs.push_back(1.0);
  }
  for (PpeSystem* s : {&grid, &chain}) {
    s->row_particle.resize(n);
    for (std::size_t r = 0; r < n; ++r) s->row_particle[r] = static_cast<std::int32_t>(r);
    s->particles = n;
  }
  // The V-cycle: a fresh hierarchy solves the grid within the 15 iterations.
  auto solver = make_ppe_solver("amg_hypre", 1e-8, 15, PpeFailure::report, 100, AmgCycle::v);
  std::vector<double> xc(n, 0.0), xg(n, 0.0);
  const PpeSolveInfo first = solver->solve(chain, xc);
  ASSERT_TRUE(first.converged) << first.iterations << " iterations, residual " << first.residual;
  const PpeSolveInfo second = solver->solve(grid, xg);
  EXPECT_TRUE(second.converged) << second.iterations << " iterations, residual " << second.residual;
  EXPECT_FALSE(second.reused_preconditioner);  // rebuilt after the kept one failed
  EXPECT_EQ(second.setups, 1);                 // the rebuild (the kept one came from the first solve)
  EXPECT_GT(second.iterations, 15);            // the failed attempt's 15 are counted too
  double err = 0.0;
  for (std::size_t i = 0; i < n; ++i) err = std::max(err, std::abs(xg[i] - exact[i]));
  EXPECT_LT(err, 1e-5);  // relative residual 1e-8, cond ~ 400, max|x*| ~ 1.5
}

// A system stored once (PpeSystem::upper_only, as assemble_ppe gives amg_hypre
// from kAmgUpperTriangleRows rows on) is solved as its rows are: the same
// solution to the tolerance, with a hierarchy built every solve and kept.
TEST(PpeHypre, SolvesASystemStoredOnceAsItsRows) {
  if (!hypre_ppe_available()) GTEST_SKIP() << "built without hypre (libhypre-dev not found by CMake)";
  constexpr int nx = 100;  // 10 000 particles: several blocks of the stored-once product
  constexpr double l0 = 0.01;
  const test::LatticeTank t = test::lattice_tank(nx, l0);
  const auto lap = test::list_for(t.pos, 4.0 * l0);
  const auto c = square_lattice_constants(l0, 4.0 * l0);
  std::vector<double> src(t.pos.size());
  for (std::size_t i = 0; i < t.pos.size(); ++i) src[i] = 1000.0 * std::sin(0.05 * static_cast<double>(i % nx));
  PpeSystem rows, once;
  std::vector<std::int32_t> u;
  assemble_ppe(lap, t.role, t.surface, src, c.n0, c.lambda0, rows, u, 1e-3, {}, false);
  assemble_ppe(lap, t.role, t.surface, src, c.n0, c.lambda0, once, u, 1e-3, {}, false, 0);
  ASSERT_TRUE(once.upper_only);
  for (int every : {1, 4}) {
    auto a = make_ppe_solver("amg_hypre", 1e-10, 200, PpeFailure::report, every);
    auto b = make_ppe_solver("amg_hypre", 1e-10, 200, PpeFailure::report, every);
    std::vector<double> xr(rows.rows(), 0.0), xo(once.rows(), 0.0);
    for (int solve = 0; solve < 2; ++solve) {  // the second on a kept hierarchy when every = 4
      const PpeSolveInfo ir = a->solve(rows, xr);
      const PpeSolveInfo io = b->solve(once, xo);
      ASSERT_TRUE(ir.converged && io.converged) << ir.residual << " " << io.residual;
      EXPECT_LE(io.residual, 1e-10 * 1.0001);  // the true residual, from the stored-once product
      // The same cycle and PCG, products summed in another order: the
      // iterations agree within one.
      EXPECT_LE(std::abs(io.iterations - ir.iterations), 1) << "every " << every << ", solve " << solve;
    }
    // Both to a relative residual of 1e-10 with the same cycle: measured
    // 1.0e-12 apart (the bound cond x residual, cond ~ 1e3-1e4, would allow
    // 1e-6); 1e-10 keeps a margin of 100 and fails on any product error
    // above the solves' own.
    EXPECT_LT(test::relative_max_difference(xo, xr), 1e-10) << "every " << every;
  }
}

// MpsFluid with amg_hypre on a PPE of more than kAmgUpperTriangleRows rows
// (105 000 fluid particles, sorted by cell as a run has them) steps on the
// matrix stored once and gives the pressure that cg_ic gives on its rows.
TEST(PpeHypre, MpsFluidStepsOnTheMatrixStoredOnceAbove100000Rows) {
  if (!hypre_ppe_available()) GTEST_SKIP() << "built without hypre (libhypre-dev not found by CMake)";
  auto scene = [](const std::string& solver) {
    return "name: t\nspacing: 0.001\ndomain: {min: [-0.01, -0.01], max: [0.32, 0.4]}\nbody_force: [0, -9.81]\n"
           "time: {end: 0.001, dt: 1.0e-4}\nmaterials: {water: {type: fluid, density: 1000, viscosity: 1.0e-6}}\n"
           "regions:\n"
           "  - {name: water, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [0.299, 0.349]}\n"
           "  - {name: tank, kind: wall, shape: wall, min: [0, 0], max: [0.3, 0.36], sides: [left, right, bottom],"
           " layers: 2, dummy_layers: 2}\n"
           "physics:\n  - fluid: {solver: " + solver + ", tolerance: 1.0e-10, amg_setup_every: 2}\n";
  };
  test::CaseRun amg(test::CaseRun::Text{scene("amg_hypre")}, true);
  test::CaseRun ref(test::CaseRun::Text{scene("cg_ic")}, true);
  amg.steps(2);  // the second on a kept hierarchy
  ref.steps(2);
  EXPECT_TRUE(amg.fluid->ppe_stored_once());
  EXPECT_FALSE(ref.fluid->ppe_stored_once());
  for (const auto& r : amg.fluid->records()) EXPECT_TRUE(r.converged) << r.residual;
  ASSERT_GT(amg.fluid->records().back().unknowns, 100000U);
  auto pa = amg.particles.field<double>("pressure");
  auto pr = ref.particles.field<double>("pressure");
  ASSERT_GT(*std::max_element(pr.begin(), pr.end()), 100.0);  // the column's weight: about rho g h = 3.4 kPa at the bottom
  // Both solved to a relative residual of 1e-10 (different solvers: cg_ic's
  // iterates converge differently): measured 3.4e-10 of the largest value
  // apart; 1e-8 keeps a margin of 30 (cond(A) x residual, cond ~ 1e5 here,
  // would allow 1e-5).
  EXPECT_LT(test::relative_max_difference(pa, pr), 1e-8);
}

}  // namespace
}  // namespace mpsfsi
