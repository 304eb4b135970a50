// Unit tests of the stabilised options (docs/fluid.md, "Stability options"):
// the higher-order source of Khayyer & Gotoh (2009) with ECS (2011), the
// gradient-corrected Eq. (11) and the hyperviscosity, each on a case with a known answer.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/kernel.hpp"
#include "common/operators.hpp"
#include "fluid/mps_kernels.hpp"
#include "tests/fluid/fluid_test_util.hpp"

namespace mpsfsi {
namespace {

using test::lattice;
using test::at;
using test::list_for;

constexpr double l0 = 0.01;

TEST(HsSource, RateOfAUniformExpansionMatchesTheNumberDensityDerivative) {
  // u = a x stretches the lattice by (1 + a t): n_i(t) = sum_j w(r_ij (1 + a t)).
  // The HS source rho/(n0 dt) Dn/Dt must equal rho/(n0 dt) dn/dt, taken here by
  // a central difference of Eq. (7) on the stretched lattices (independent code).
  const int nx = 11;
  auto pos = lattice(nx, nx, l0);
  const double re = 2.1 * l0;
  auto nl = list_for(pos, re);
  const auto c = square_lattice_constants(l0, re);
  const double a = 0.7, h = 1e-5;
  std::vector<Vec2> u(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) u[i] = a * pos[i];
  std::vector<double> n(pos.size()), s(pos.size());
  number_density(nl, n);
  const double rho = 1000.0, dt = 1e-3;
  hs_source(nl, pos, u, n, c.n0, re, rho, dt, false, 0.0, s);
  auto stretched = [&](double f) {
    std::vector<Vec2> q(pos.size());
    for (std::size_t i = 0; i < pos.size(); ++i) q[i] = f * pos[i];
    std::vector<double> m(pos.size());
    // Same pairs (scaling by 1 +- 1e-5 moves no pair across re: the lattice
    // distances are >= 0.1 l0 from re = 2.1 l0).
    NeighbourList l = nl;
    for (std::size_t i = 0; i < q.size(); ++i)
      for (std::size_t k = l.begin(i); k < l.end(i); ++k) l.distance[k] = norm(q[l.index[k]] - q[i]);
    number_density(l, m);
    return m;
  };
  const auto np = stretched(1.0 + a * h), nm = stretched(1.0 - a * h);
  const std::size_t i = at(5, 5, nx);
  const double dndt = (np[i] - nm[i]) / (2.0 * h);
  const double expect = rho / (c.n0 * dt) * dndt;
  ASSERT_LT(expect, 0.0);  // expansion: the number density falls
  // Central difference: error O(h^2) relative ~1e-10; 1e-7 leaves room for rounding.
  EXPECT_NEAR(s[i], expect, 1e-7 * std::abs(expect));
}

TEST(HsSource, EcsAndGammaTermsAddTheirClosedForms) {
  // Two particles approaching along x: n_i and Dn/Dt by hand, then the ECS and
  // gamma terms of Khayyer & Gotoh (2011) from their formulas.
  std::vector<Vec2> pos{{0.0, 0.0}, {1.5 * l0, 0.0}};
  std::vector<Vec2> u{{0.1, 0.0}, {-0.1, 0.0}};
  const double re = 2.1 * l0;
  auto nl = list_for(pos, re);
  std::vector<double> n(2);
  number_density(nl, n);
  const double n0 = 0.9, rho = 1000.0, dt = 1e-3, gamma = 0.05;
  std::vector<double> s(2);
  hs_source(nl, pos, u, n, n0, re, rho, dt, true, gamma, s);
  const double r = 1.5 * l0;
  const double rate = -re / (r * r * r) * (r * -0.2);  // x_ij . u_ij = 1.5 l0 * (-0.2)
  const double err = (n[0] - n0) / n0;
  const double expect = rho / (n0 * dt) * rate * (1.0 + std::abs(err)) +
                        std::abs(dt * rate / n0) * rho / (dt * dt) * err + gamma * rho / (dt * dt) * err;
  EXPECT_NEAR(s[0], expect, 1e-12 * std::abs(expect));  // same arithmetic: rounding only
  EXPECT_NEAR(s[1], expect, 1e-12 * std::abs(expect));  // symmetric pair
}

TEST(CorrectedGradient, ExactForALinearFieldOnADisorderedCloud) {
  // Khayyer & Gotoh (2011) GC with q_i = p_i: the corrective matrix makes the
  // gradient exact for every linear field on any arrangement.
  const int nx = 12;
  auto pos = lattice(nx, nx, l0);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> d(-0.25 * l0, 0.25 * l0);
  for (auto& q : pos) q += Vec2{d(gen), d(gen)};
  const double re = 2.1 * l0;
  auto nl = list_for(pos, re);
  const auto c = square_lattice_constants(l0, re);
  std::vector<Role> role(pos.size(), Role::fluid);
  const Vec2 b{1.0e4, -9810.0};  // Pa/m
  std::vector<double> p(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) p[i] = 3000.0 + dot(b, pos[i]);
  std::vector<Vec2> g(pos.size()), g11(pos.size());
  pressure_gradient_corrected(nl, role, pos, p, c.n0, false, g);
  pressure_gradient(nl, role, pos, p, c.n0, g11);
  const std::size_t i = at(6, 6, nx);
  EXPECT_NEAR(g[i].x, b.x, 1e-9 * norm(b));  // exact up to rounding of the 2x2 solve
  EXPECT_NEAR(g[i].y, b.y, 1e-9 * norm(b));
  // Eq. (11) with the minimum on the same cloud is off by the repulsion term
  // (p_i - p^_i) sum x_ij w/r^2, which the disorder makes non-zero.
  EXPECT_GT(norm(g11[i] - b), 1e-3 * norm(b));  // 0.25 l0 disorder: errors of several percent expected
}

TEST(CorrectedGradient, WithTheMinimumEqualsEq11OnAFullLattice) {
  // On a full square lattice the corrective matrix is the identity
  // (d/n0 sum x x^T w/r^2 = I), so gc_minimum reproduces Eq. (11).
  const int nx = 9;
  auto pos = lattice(nx, nx, l0);
  const double re = 2.1 * l0;
  auto nl = list_for(pos, re);
  const auto c = square_lattice_constants(l0, re);
  std::vector<Role> role(pos.size(), Role::fluid);
  std::vector<double> p(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) p[i] = 100.0 * std::sin(50.0 * pos[i].x) + 7e3 * pos[i].y * pos[i].y;
  std::vector<Vec2> g(pos.size()), g11(pos.size());
  pressure_gradient_corrected(nl, role, pos, p, c.n0, true, g);
  pressure_gradient(nl, role, pos, p, c.n0, g11);
  const std::size_t i = at(4, 4, nx);
  EXPECT_NEAR(g[i].x, g11[i].x, 1e-10 * norm(g11[i]));  // rounding of the lattice sums
  EXPECT_NEAR(g[i].y, g11[i].y, 1e-10 * norm(g11[i]));
}

TEST(Hyperviscosity, ZeroForALinearFieldAndDampsTheTwoSpacingMode) {
  const int nx = 21;
  auto pos = lattice(nx, nx, l0);
  const double re = 4.0 * l0;
  auto nl = list_for(pos, re);
  const auto c = square_lattice_constants(l0, re);
  std::vector<Role> role(pos.size(), Role::fluid);
  std::vector<Vec2> u(pos.size()), scratch(pos.size()), out(pos.size());
  const double nu4 = 1e-8, dt = 1e-3;
  // A linear velocity field: both Laplacians vanish inside, u* unchanged.
  for (std::size_t i = 0; i < pos.size(); ++i) u[i] = {3.0 * pos[i].y, -2.0 * pos[i].x};
  out = u;
  hyperviscosity(nl, role, u, nu4, c.n0, c.lambda0, dt, scratch, out);
  const std::size_t i = at(10, 10, nx);  // 10 spacings from the edges > 2 re
  EXPECT_NEAR(out[i].x, u[i].x, 1e-12);  // rounding of the lattice sums of a linear field
  EXPECT_NEAR(out[i].y, u[i].y, 1e-12);
  // Rows alternating +-1 m/s in x (the 2-spacing mode): <lap u> = -L u with
  // L = 2d/(lambda0 n0) * 2 sum_{odd dy} w, so the step multiplies u by
  // 1 - dt nu4 L^2 (second Laplacian of the same mode).
  double odd = 0.0;
  for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) {
    const long dy = std::lround((pos[nl.index[k]].y - pos[i].y) / l0);
    if (dy % 2 != 0) odd += nl.w(k);
  }
  const double L = 2.0 * 2.0 / (c.lambda0 * c.n0) * 2.0 * odd;
  for (std::size_t j = 0; j < pos.size(); ++j) u[j] = {((j / nx) % 2 == 0) ? 1.0 : -1.0, 0.0};
  out = u;
  hyperviscosity(nl, role, u, nu4, c.n0, c.lambda0, dt, scratch, out);
  const double expect = u[i].x * (1.0 - dt * nu4 * L * L);
  ASSERT_LT(expect, u[i].x);  // damped
  EXPECT_NEAR(out[i].x, expect, 1e-10);  // rounding only: the mode is an eigenvector inside
}

}  // namespace
}  // namespace mpsfsi
