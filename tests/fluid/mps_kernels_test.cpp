// Unit tests of the pieces of the MPS step, each on a case with a known answer.
#include "fluid/mps_kernels.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/kernel.hpp"
#include "common/operators.hpp"
#include "tests/fluid/fluid_test_util.hpp"
#include "fluid/ppe_solver.hpp"

namespace mpsfsi {
namespace {

using test::lattice;
using test::at;
using test::list_for;

constexpr double l0 = 0.01;

TEST(ExplicitVelocity, QuadraticFieldAndGravityOnFullLattice) {
  // u = (y^2 / l0, 0): lap u_x = 2/l0 exactly for the lambda0 Laplacian on a
  // full square lattice (sum dy^2 w = lambda0 n0 / 2 by symmetry).
  const int nx = 15;
  auto pos = lattice(nx, nx, l0);
  const double re = 4.0 * l0;
  auto nl = list_for(pos, re);
  const auto c = square_lattice_constants(l0, re);
  std::vector<Role> role(pos.size(), Role::fluid);
  std::vector<Vec2> u(pos.size()), out(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) u[i] = {pos[i].y * pos[i].y / l0, 0.3};
  const double nu = 1e-3, dt = 1e-3;
  const Vec2 g{0.0, -9.81};
  explicit_velocity(nl, role, u, nu, g, c.n0, c.lambda0, dt, out);
  const std::size_t i = at(7, 7, nx);  // 7 spacings from every edge > re = 4 l0
  const double expect_x = u[i].x + dt * nu * 2.0 / l0;
  const double expect_y = 0.3 + dt * g.y;
  EXPECT_NEAR(out[i].x, expect_x, 1e-12 * std::abs(expect_x));  // rounding only: exact on the lattice
  EXPECT_NEAR(out[i].y, expect_y, 1e-12);                       // uniform u_y: Laplacian exactly 0
}

TEST(ExplicitVelocity, DummiesAndNonFluidAreLeftOut) {
  auto pos = lattice(9, 9, l0);
  auto nl = list_for(pos, 4.0 * l0);
  const auto c = square_lattice_constants(l0, 4.0 * l0);
  std::vector<Role> role(pos.size(), Role::dummy);
  const std::size_t i = at(4, 4, 9);
  role[i] = Role::fluid;
  std::vector<Vec2> u(pos.size(), Vec2{5.0, 5.0}), out(pos.size());
  u[i] = {1.0, 0.0};
  explicit_velocity(nl, role, u, 1.0, Vec2{}, c.n0, c.lambda0, 1.0, out);
  // Only dummies around: no viscous exchange, u* = u exactly.
  EXPECT_EQ(out[i].x, 1.0);  // exact: no terms added
  EXPECT_EQ(out[0].x, 5.0);  // non-fluid copied
}

TEST(FreeSurface, TopRowsOfABlockAndALoneParticle) {
  const int nx = 12;
  auto pos = lattice(nx, nx, l0);
  pos.push_back({0.5, 0.5});  // far away from everything
  const double re = 2.1 * l0;
  auto nl = list_for(pos, re);
  const auto c = square_lattice_constants(l0, re);
  std::vector<Role> role(pos.size(), Role::fluid);
  std::vector<double> n(pos.size());
  number_density(nl, n);
  std::vector<std::uint8_t> s(pos.size());
  detect_free_surface(nl, role, n, 0.97, c.n0, 0.85 * c.neighbours, s);
  EXPECT_EQ(s[at(6, nx - 1, nx)], 1);  // top row: missing two rows of neighbours
  EXPECT_EQ(s[at(6, nx - 2, nx)], 0);  // second row: n = n0 - w(2 l0) = 0.992 n0 > 0.97 n0
  EXPECT_EQ(s[at(6, 6, nx)], 0);       // interior
  EXPECT_EQ(s[at(0, 6, nx)], 1);       // side
  EXPECT_EQ(s.back(), 1);              // lone particle
}

TEST(PpeSource, ClassicValue) {
  std::vector<double> n{10.0, 11.0}, s(2);
  classic_source(n, 10.0, 1000.0, 1e-3, 1.0, s);
  EXPECT_DOUBLE_EQ(s[0], 0.0);      // n = n0: no source
  EXPECT_NEAR(s[1], 1e8, 1e8 * 1e-14);  // rho/dt^2 (n - n0)/n0 = 1e9 * 0.1, rounding only
}

TEST(PpeSource, MixedSourceOfAUniformExpansion) {
  // u = a x: div u = 2a exactly by Eq. (9) on a full lattice (normalised by n0).
  const int nx = 11;
  auto pos = lattice(nx, nx, l0);
  const double re = 2.1 * l0;
  auto nl = list_for(pos, re);
  const auto c = square_lattice_constants(l0, re);
  std::vector<Role> role(pos.size(), Role::fluid);
  const double a = 0.7;
  std::vector<Vec2> u(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) u[i] = a * pos[i];
  std::vector<double> n(pos.size()), s(pos.size());
  number_density(nl, n);
  const double rho = 1000.0, dt = 1e-3;
  mixed_source(nl, role, pos, u, n, c.n0, rho, dt, 0.01, s);
  const std::size_t i = at(5, 5, nx);
  const double expect = -rho / dt * 2.0 * a;  // n_i = n0 inside: the density term is 0
  EXPECT_NEAR(s[i], expect, 1e-10 * std::abs(expect));  // rounding of the lattice sums
}

// Manufactured solution: p given, s = -lap p computed by the independent
// common/operators implementation; assemble_ppe + each solver must give p back.
class PpeManufactured : public ::testing::TestWithParam<const char*> {};

TEST_P(PpeManufactured, RecoversTheField) {
  const int nx = 20;
  auto pos = lattice(nx, nx, l0);
  const double re = 4.0 * l0;
  auto nl = list_for(pos, re);
  const auto c = square_lattice_constants(l0, re);
  std::vector<Role> role(pos.size(), Role::fluid);
  std::vector<std::uint8_t> surface(pos.size(), 0);
  std::vector<double> p(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) {
    const double x = pos[i].x / (nx * l0), y = pos[i].y / (nx * l0);
    // Boundary ring of 3 rows (any side) is Dirichlet p = 0; inside a smooth bump.
    const int a = static_cast<int>(i) % nx, b = static_cast<int>(i) / nx;
    const bool edge = a < 3 || b < 3 || a >= nx - 3 || b >= nx - 3;
    surface[i] = edge ? 1 : 0;
    p[i] = edge ? 0.0 : 100.0 * std::sin(3.0 * x + 1.0) * std::cos(2.0 * y) + 50.0;
  }
  std::vector<double> lap(pos.size()), s(pos.size());
  laplacian_lambda(nl, p, c.n0, c.lambda0, lap);
  for (std::size_t i = 0; i < pos.size(); ++i) s[i] = -lap[i];
  PpeSystem sys;
  std::vector<std::int32_t> unknown;
  assemble_ppe(nl, role, surface, s, c.n0, c.lambda0, sys, unknown);
  ASSERT_EQ(sys.rows(), static_cast<std::size_t>((nx - 6) * (nx - 6)));
  auto solver = make_ppe_solver(GetParam(), 1e-12, 5000);
  std::vector<double> x(sys.rows(), 0.0);
  const auto info = solver->solve(sys, x);
  EXPECT_TRUE(info.converged);
  double err = 0.0, ref = 0.0;
  for (std::size_t i = 0; i < pos.size(); ++i)
    if (unknown[i] >= 0) {
      err = std::max(err, std::abs(x[static_cast<std::size_t>(unknown[i])] - p[i]));
      ref = std::max(ref, std::abs(p[i]));
    }
  // Relative residual 1e-12 and a condition number below ~1e3 for 14x14
  // unknowns: the error bound is ~1e-9; 1e-7 leaves margin for rounding.
  EXPECT_LT(err / ref, 1e-7);
}

INSTANTIATE_TEST_SUITE_P(Solvers, PpeManufactured, ::testing::Values("cg_ic", "cg_diag", "cholmod", "cg_ic_eigen"));

TEST(PpeAssembly, CompressibilityAddsToTheDiagonalOnly) {
  // -<lap p>_i + c p_i = s_i scaled by lambda0 n0/(2d): A_ii grows by
  // lambda0 n0/(2d) c, off-diagonals and rhs unchanged.
  const int nx = 10;
  auto pos = lattice(nx, nx, l0);
  auto nl = list_for(pos, 3.1 * l0);
  const auto c = square_lattice_constants(l0, 3.1 * l0);
  std::vector<Role> role(pos.size(), Role::fluid);
  std::vector<std::uint8_t> surface(pos.size(), 0);
  std::fill(surface.end() - nx, surface.end(), std::uint8_t{1});
  std::vector<double> s(pos.size(), 1000.0);
  PpeSystem a, b;
  std::vector<std::int32_t> ua, ub;
  const double compress = 1000.0 * 0.45e-9 / (1e-3 * 1e-3);  // rho kappa / dt^2, 1/m^2
  assemble_ppe(nl, role, surface, s, c.n0, c.lambda0, a, ua);
  assemble_ppe(nl, role, surface, s, c.n0, c.lambda0, b, ub, compress);
  ASSERT_EQ(a.value.size(), b.value.size());
  const double shift = c.lambda0 * c.n0 / 4.0 * compress;  // d = 2
  for (std::size_t r = 0; r < a.rows(); ++r) {
    EXPECT_EQ(a.rhs[r], b.rhs[r]);
    for (auto k = a.row_start[r]; k < a.row_start[r + 1]; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const bool diag = a.column[kk] == static_cast<std::int32_t>(r);
      // Same arithmetic plus one addition: rounding of the diagonal only.
      EXPECT_NEAR(b.value[kk] - a.value[kk], diag ? shift : 0.0, 1e-12 * std::abs(a.value[kk]));
    }
  }
}

// sort_columns = false (for amg_hypre, issue 4 speed) keeps each row's
// entries in neighbour-list order: the same entries, bit for bit, as the
// sorted assembly, and refused by the solvers that read rows in order.
TEST(PpeAssembly, UnsortedRowsHoldTheSameEntriesAndSortedSolversRefuseThem) {
  const int nx = 14;
  auto pos = lattice(nx, nx, l0);
  auto nl = list_for(pos, 4.0 * l0);
  const auto c = square_lattice_constants(l0, 4.0 * l0);
  std::vector<Role> role(pos.size(), Role::fluid);
  std::fill(role.begin(), role.begin() + nx, Role::wall);
  std::vector<std::uint8_t> surface(pos.size(), 0);
  std::fill(surface.end() - nx, surface.end(), std::uint8_t{1});
  std::vector<double> s(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) s[i] = 1000.0 * std::sin(0.7 * static_cast<double>(i));
  PpeSystem a, b;
  std::vector<std::int32_t> ua, ub;
  assemble_ppe(nl, role, surface, s, c.n0, c.lambda0, a, ua);
  assemble_ppe(nl, role, surface, s, c.n0, c.lambda0, b, ub, 0.0, {}, false);
  EXPECT_TRUE(a.columns_sorted);
  EXPECT_FALSE(b.columns_sorted);
  ASSERT_EQ(a.row_start, b.row_start);
  EXPECT_EQ(ua, ub);
  EXPECT_EQ(a.rhs, b.rhs);
  std::size_t unsorted_rows = 0;
  for (std::size_t r = 0; r < a.rows(); ++r) {
    const auto lo = static_cast<std::size_t>(a.row_start[r]), hi = static_cast<std::size_t>(a.row_start[r + 1]);
    std::vector<std::pair<std::int32_t, double>> ea, eb;
    for (std::size_t k = lo; k < hi; ++k) {
      ea.emplace_back(a.column[k], a.value[k]);
      eb.emplace_back(b.column[k], b.value[k]);
    }
    EXPECT_TRUE(std::is_sorted(ea.begin(), ea.end()));
    unsorted_rows += std::is_sorted(eb.begin(), eb.end()) ? 0 : 1;
    std::sort(eb.begin(), eb.end());
    // The same arithmetic in the same order (the row's entries are computed
    // before the sort): equal bits.
    EXPECT_EQ(ea, eb) << "row " << r;
  }
  // The neighbour list is in cell order, so rows come out of order (else
  // this test would not tell the two assemblies apart).
  EXPECT_GT(unsorted_rows, a.rows() / 2);
  for (const char* name : {"cg_ic", "cg_diag", "cholmod", "cg_ic_eigen"}) {
    auto solver = make_ppe_solver(name, 1e-8, 100);
    EXPECT_TRUE(solver->needs_sorted_columns()) << name;
    std::vector<double> x(b.rows(), 0.0);
    try {
      solver->solve(b, x);
      ADD_FAILURE() << name << " solved a system with unsorted rows";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("sort_columns"), std::string::npos) << e.what();
    }
  }
}

TEST(PpeSolver, WarmStartFromTheSolutionNeedsNoIterations) {
  const int nx = 16;
  auto pos = lattice(nx, nx, l0);
  auto nl = list_for(pos, 4.0 * l0);
  const auto c = square_lattice_constants(l0, 4.0 * l0);
  std::vector<Role> role(pos.size(), Role::fluid);
  std::vector<std::uint8_t> surface(pos.size(), 0);
  std::fill(surface.end() - nx, surface.end(), std::uint8_t{1});  // top row Dirichlet
  std::vector<double> s(pos.size(), 1000.0);
  PpeSystem sys;
  std::vector<std::int32_t> unknown;
  assemble_ppe(nl, role, surface, s, c.n0, c.lambda0, sys, unknown);
  auto solver = make_ppe_solver("cg_ic", 1e-8, 5000);
  std::vector<double> x(sys.rows(), 0.0);
  const auto cold = solver->solve(sys, x);
  const auto warm = solver->solve(sys, x);
  EXPECT_TRUE(cold.converged);
  EXPECT_GT(cold.iterations, 3);   // a cold start needs real work
  EXPECT_LE(warm.iterations, 1);   // the guess already meets the tolerance
}

TEST(PressureGradient, LinearFieldAndMinimumPressure) {
  // Eq. (11) with p^ = min: on a full lattice the p^ term sums to zero by
  // symmetry, so a linear p = a.x gives grad p = a exactly.
  const int nx = 11;
  auto pos = lattice(nx, nx, l0);
  const double re = 2.1 * l0;
  auto nl = list_for(pos, re);
  const auto c = square_lattice_constants(l0, re);
  std::vector<Role> role(pos.size(), Role::fluid);
  const Vec2 a{300.0, -9810.0};
  std::vector<double> p(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) p[i] = 5000.0 + dot(a, pos[i]);
  std::vector<Vec2> g(pos.size());
  pressure_gradient(nl, role, pos, p, c.n0, g);
  const std::size_t i = at(5, 5, nx);
  EXPECT_NEAR(g[i].x, a.x, 1e-9 * norm(a));  // rounding of the lattice sums
  EXPECT_NEAR(g[i].y, a.y, 1e-9 * norm(a));
  // A particle at the top edge with uniform p: p_j - p^ = 0, no force at all.
  std::fill(p.begin(), p.end(), 700.0);
  pressure_gradient(nl, role, pos, p, c.n0, g);
  EXPECT_EQ(norm(g[at(5, nx - 1, nx)]), 0.0);  // exact: every term is 0
}

TEST(Collision, ApproachingPairExchangesNormalMomentum) {
  std::vector<Vec2> pos{{0.0, 0.0}, {0.004, 0.0}, {0.0, 0.1}, {0.004, 0.1}};
  std::vector<Vec2> u{{1.0, 0.5}, {-1.0, 0.0}, {-1.0, 0.0}, {1.0, 0.0}};  // pair 2: separating
  std::vector<Role> role(4, Role::fluid);
  auto nl = list_for(pos, 2.1 * l0);
  std::vector<Vec2> out(4);
  const double e = 0.2;
  const auto pairs = collide(nl, role, pos, u, 0.5 * l0, e, out);
  EXPECT_EQ(pairs, 2u);  // i=0 and i=1 see each other; the separating pair none
  // Relative normal velocity 2 reversed to -2e; tangential kept; momentum conserved.
  EXPECT_NEAR(out[0].x - out[1].x, -2.0 * e, 1e-14);  // rounding
  EXPECT_NEAR(out[0].x + out[1].x, 0.0, 1e-14);       // momentum (equal masses)
  EXPECT_EQ(out[0].y, 0.5);                           // tangential untouched, exact
  EXPECT_EQ(out[2].x, -1.0);                          // separating: unchanged, exact
}

}  // namespace
}  // namespace mpsfsi
