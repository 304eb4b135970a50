// fluid/surface_pressure.hpp (surface_pressure: extrapolated) and the
// Dirichlet values it hands to assemble_ppe.
#include "fluid/surface_pressure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/kernel.hpp"
#include "common/operators.hpp"
#include "fluid/ppe_solver.hpp"
#include "tests/fluid/fluid_test_util.hpp"

namespace mpsfsi {
namespace {

using test::at;
using test::lattice;
using test::list_for;

constexpr double l0 = 0.01, rho = 1000.0, g = 9.81;

TEST(ExtrapolatedSurfacePressure, FlatSurfaceGetsRhoGHalfASpacing) {
  // The top row of a lattice block: the outward normal is +y by symmetry, so
  // q = rho g l0/2 = 49.05 Pa exactly (up to the rounding of the moment sum).
  constexpr int nx = 12, ny = 8;
  constexpr std::size_t np = static_cast<std::size_t>(nx) * ny;
  auto pos = lattice(nx, ny, l0);
  ASSERT_EQ(pos.size(), np);
  auto nl = list_for(pos, 2.1 * l0);
  std::vector<Role> role(np, Role::fluid);
  std::vector<std::uint8_t> surface(np, 0);
  for (std::size_t i = np - nx; i < np; ++i) surface[i] = 1;  // the top row
  std::vector<double> q(np, -1.0);
  extrapolated_surface_pressure(nl, role, pos, surface, Vec2{0.0, -g}, rho, 0.5 * l0, 0.5 * l0, q);
  for (int a = 2; a < nx - 2; ++a) EXPECT_NEAR(q[at(a, ny - 1, nx)], rho * g * 0.5 * l0, 1e-9);
  // The corner particles see their neighbours below and to one side: the normal
  // tilts by 45 degrees or less, so 0 < q < rho g l0/2.
  EXPECT_GT(q[at(0, ny - 1, nx)], 0.5 * rho * g * 0.5 * l0);
  EXPECT_LT(q[at(0, ny - 1, nx)], rho * g * 0.5 * l0);
  for (int b = 0; b < ny - 1; ++b)
    for (int a = 0; a < nx; ++a) EXPECT_EQ(q[at(a, b, nx)], 0.0);  // not on the surface
}

TEST(ExtrapolatedSurfacePressure, VerticalFaceAndSplashesGetZero) {
  constexpr int nx = 10, ny = 10;
  constexpr std::size_t np = static_cast<std::size_t>(nx) * ny + 1;
  auto pos = lattice(nx, ny, l0);
  pos.push_back({0.5, 0.5});  // an isolated splash, far from the block
  ASSERT_EQ(pos.size(), np);
  auto nl = list_for(pos, 2.1 * l0);
  std::vector<Role> role(np, Role::fluid);
  std::vector<std::uint8_t> surface(np, 0);
  for (int b = 3; b < ny - 3; ++b) surface[at(nx - 1, b, nx)] = 1;  // the right face, away from the corners
  surface[np - 1] = 1;
  std::vector<double> q(np, -1.0);
  extrapolated_surface_pressure(nl, role, pos, surface, Vec2{0.0, -g}, rho, 0.5 * l0, 0.5 * l0, q);
  // Outward normal +x, perpendicular to g: no hydrostatic gradient across the face.
  for (int b = 3; b < ny - 3; ++b) EXPECT_NEAR(q[at(nx - 1, b, nx)], 0.0, 1e-9);
  EXPECT_EQ(q.back(), 0.0);  // no neighbours: no normal, p = 0 as in the paper
  // A wall particle on the surface keeps p = 0.
  role[at(4, ny - 1, nx)] = Role::wall;
  surface[at(4, ny - 1, nx)] = 1;
  extrapolated_surface_pressure(nl, role, pos, surface, Vec2{0.0, -g}, rho, 0.5 * l0, 0.5 * l0, q);
  EXPECT_EQ(q[at(4, ny - 1, nx)], 0.0);
}

TEST(ExtrapolatedSurfacePressure, AssemblyRecoversTheHydrostaticField) {
  // Manufactured: p = rho g (H - y) with H = top row + l0/2, the source
  // s = -<lap p> computed by common/operators over the same neighbourhoods (the
  // rows under the surface have truncated ones). The top row is the surface with
  // the extrapolated value (which is p there), the ring of 3 rows on the other
  // sides is Dirichlet with p. The solve must give p back in the interior; with
  // the paper's p = 0 on the top row it cannot.
  const int nx = 16, ny = 16;
  auto pos = lattice(nx, ny, l0);
  const double re = 3.1 * l0;
  auto nl = list_for(pos, re);
  auto nd = list_for(pos, 2.1 * l0);
  const auto c = square_lattice_constants(l0, re);
  const double H = (ny - 1) * l0 + 0.5 * l0;
  std::vector<Role> role(pos.size(), Role::fluid);
  std::vector<std::uint8_t> surface(pos.size(), 0), top(pos.size(), 0);
  std::vector<double> exact(pos.size()), value(pos.size(), 0.0), lap(pos.size()), s(pos.size());
  for (int b = 0; b < ny; ++b)
    for (int a = 0; a < nx; ++a) {
      const std::size_t i = at(a, b, nx);
      exact[i] = rho * g * (H - pos[i].y);
      const bool ring = a < 3 || a >= nx - 3 || b < 3;
      surface[i] = (ring || b == ny - 1) ? 1 : 0;
      top[i] = (b == ny - 1 && !ring) ? 1 : 0;
      if (ring) value[i] = exact[i];
    }
  laplacian_lambda(nl, exact, c.n0, c.lambda0, lap);
  for (std::size_t i = 0; i < pos.size(); ++i) s[i] = -lap[i];
  std::vector<double> q(pos.size(), 0.0);
  extrapolated_surface_pressure(nd, role, pos, top, Vec2{0.0, -g}, rho, 0.5 * l0, 0.5 * l0, q);
  for (std::size_t i = 0; i < pos.size(); ++i)
    if (top[i]) value[i] = q[i];
  PpeSystem sys;
  std::vector<std::int32_t> unknown;
  assemble_ppe(nl, role, surface, s, c.n0, c.lambda0, sys, unknown, 0.0, value);
  auto solver = make_ppe_solver("cholmod", 1e-12, 10);
  std::vector<double> x(sys.rows(), 0.0);
  ASSERT_TRUE(solver->solve(sys, x).converged);
  double err = 0.0;
  for (std::size_t i = 0; i < pos.size(); ++i)
    if (unknown[i] >= 0) err = std::max(err, std::abs(x[static_cast<std::size_t>(unknown[i])] - exact[i]));
  // A direct solve of a system whose exact solution is the field: rounding only
  // (1e-9 of the 1.5 kPa scale).
  EXPECT_LT(err, 1e-9 * rho * g * H);
  for (int a = 3; a < nx - 3; ++a) EXPECT_NEAR(value[at(a, ny - 1, nx)], exact[at(a, ny - 1, nx)], 1e-9);
  // The same system with the paper's p = 0 on the top row: the field is off by
  // about rho g l0/2 near the surface.
  for (std::size_t i = 0; i < pos.size(); ++i)
    if (top[i]) value[i] = 0.0;
  assemble_ppe(nl, role, surface, s, c.n0, c.lambda0, sys, unknown, 0.0, value);
  std::vector<double> y(sys.rows(), 0.0);
  ASSERT_TRUE(solver->solve(sys, y).converged);
  const std::size_t below = at(nx / 2, ny - 2, nx);
  EXPECT_GT(exact[below] - y[static_cast<std::size_t>(unknown[below])], 0.3 * rho * g * 0.5 * l0);
}

}  // namespace
}  // namespace mpsfsi
