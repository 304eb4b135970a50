// Unit tests of the spring model (Eqs. 14-21) and its assembled matrix.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "solid/spring_model.hpp"
#include "solid/spring_system.hpp"
#include "solid_test_util.hpp"

namespace mpsfsi {
namespace {

// Particles of an n x n block at least m spacings from every edge.
bool interior(const Vec2& p, double l0, int n, int m) {
  const double lo = m * l0 - 1e-9, hi = (n - 1 - m) * l0 + 1e-9;
  return p.x >= lo && p.x <= hi && p.y >= lo && p.y <= hi;
}

TEST(SpringModel, LameConstantsEq2Eq3) {
  // E = 1e7, ν = 0.3: μ = E/2.6, plane stress λ = 0.3E/(1.3·0.7), plane strain 0.3E/(1.3·0.4).
  const Lame ps = lame_constants(1e7, 0.3, Plane::stress);
  const Lame pe = lame_constants(1e7, 0.3, Plane::strain);
  EXPECT_NEAR(ps.mu, 1e7 / 2.6, 1e-6);  // closed form; rounding only
  EXPECT_NEAR(ps.lambda, 3e6 / 0.91, 1e-6);
  EXPECT_NEAR(pe.lambda, 3e6 / 0.52, 1e-6);
}

TEST(SpringModel, BondsAreSymmetricWith24BondsInside) {
  const double l0 = 0.5;
  const auto p = test::lattice(11, 11, l0);
  const Bonds b = test::lattice_bonds(p, l0, 3.0);
  // Centre particle: 24 bonds with w > 0 for re = 3 l0 (rings 1, √2, 2, √5, √8 l0:
  // 4+4+4+8+4; the refdata README's "28" also counts the 4 at r = 3 l0 where w = 0).
  const std::size_t c = 5 * 11 + 5;
  EXPECT_EQ(b.offset[c + 1] - b.offset[c], 24u);
  EXPECT_NEAR(b.n[c], b.n0, 1e-12 * b.n0);  // same sum, floating rounding only
  for (std::size_t e = 0; e < b.bond_count(); ++e) {
    const std::size_t m = b.mate[e];
    EXPECT_EQ(b.j[m], static_cast<std::uint32_t>(std::upper_bound(b.offset.begin(), b.offset.end(), e) -
                                                  b.offset.begin() - 1));
    EXPECT_NEAR(b.t[m].x, -b.t[e].x, 1e-14);  // t_ji = −t_ij exactly up to rounding
    EXPECT_NEAR(b.t[m].y, -b.t[e].y, 1e-14);
  }
}

TEST(SpringModel, CrackCutsBondsAcrossTheLine) {
  const double l0 = 1.0;
  const auto p = test::lattice(10, 6, l0);
  // Vertical crack at x = 4.5 from y = -1 to y = 2.5: bonds of rows 0..2 crossing x = 4.5 are cut.
  const Bonds b = test::lattice_bonds(p, l0, 3.0, {CrackSegment{{4.5, -1.0}, {4.5, 2.5}}});
  std::size_t cut = 0, crossing_low = 0;
  for (std::size_t i = 0; i < b.size(); ++i)
    for (std::size_t e = b.offset[i]; e < b.offset[i + 1]; ++e) {
      const Vec2 a = b.x0[i], c = b.x0[b.j[e]];
      const bool crosses = (a.x - 4.5) * (c.x - 4.5) < 0.0;
      // The bond's crossing height: y at x = 4.5 along the bond.
      const double yc = a.y + (c.y - a.y) * (4.5 - a.x) / (c.x - a.x);
      if (crosses && yc <= 2.5) ++crossing_low;
      if (!b.alive[e]) ++cut;
    }
  EXPECT_EQ(cut, crossing_low);  // exactly the bonds that cross the segment
  EXPECT_GT(cut, 0u);
}

// Patch test: u = G x (uniform strain plus rotation) gives the exact D = tr G and
// R = G_yx − G_xy at every particle with a full neighbourhood, exact pair stresses
// σ_ij = t·σ·t, τ_ij = s·σ·t (Eqs. 20-21), zero force (Eq. 17) and the exact
// particle stress (Eq. 19).
TEST(SpringModel, LinearFieldPatchTest) {
  const double l0 = 0.25;
  const int n = 15;
  const auto p = test::lattice(n, n, l0);
  const Bonds b = test::lattice_bonds(p, l0, 3.0);
  const double gxx = 1e-3, gxy = 4e-4, gyx = -2e-4, gyy = -5e-4;
  std::vector<Vec2> u(p.size());
  for (std::size_t k = 0; k < p.size(); ++k)
    u[k] = {gxx * p[k].x + gxy * p[k].y, gyx * p[k].x + gyy * p[k].y};
  std::vector<Lame> lame(p.size(), lame_constants(1e7, 0.3, Plane::stress));
  std::vector<double> D(p.size()), R(p.size());
  divergence_rotation(b, u, D, R);
  std::vector<Vec2> F(p.size());
  internal_force(b, lame, u, D, R, {}, F);
  std::vector<Sym2> S(p.size());
  particle_stress(b, lame, u, D, R, {}, S);
  const Lame L = lame[0];
  const double exx = gxx, eyy = gyy, exy = 0.5 * (gxy + gyx);
  const Sym2 sig{2 * L.mu * exx + L.lambda * (exx + eyy), 2 * L.mu * eyy + L.lambda * (exx + eyy),
                 2 * L.mu * exy};
  int checked = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (!interior(p[k], l0, n, 3)) continue;
    // D, R need a full neighbourhood (3 l0 from the edges). Rounding only: sums of 24
    // terms of size 1e-3.
    EXPECT_NEAR(D[k], gxx + gyy, 1e-15 * 1e3);
    EXPECT_NEAR(R[k], gyx - gxy, 1e-15 * 1e3);
    // Force and stresses use the neighbours' D and R too: 6 l0 from the edges.
    if (!interior(p[k], l0, n, 6)) continue;
    ++checked;
    // Force scale: μ ε / l0 ≈ 1e4 · 1e-3 / 0.25 · 28 terms; rounding at 1e-12 relative.
    EXPECT_NEAR(F[k].x, 0.0, 1e-6);
    EXPECT_NEAR(F[k].y, 0.0, 1e-6);
    EXPECT_NEAR(S[k].xx, sig.xx, 1e-9 * std::abs(sig.xx));
    EXPECT_NEAR(S[k].yy, sig.yy, 1e-9 * std::abs(sig.yy) + 1e-9);
    EXPECT_NEAR(S[k].xy, sig.xy, 1e-9 * std::abs(sig.xy) + 1e-9);
    for (std::size_t e = b.offset[k]; e < b.offset[k + 1]; ++e) {
      const PairStress ps = pair_stress(b, lame, u, D, R, {}, k, e);
      EXPECT_NEAR(ps.sigma, sig.nn(b.t[e]), 1e-9 * 1e4);  // Eq. (20) exact for uniform strain
      EXPECT_NEAR(ps.tau, sig.sn(b.t[e]), 1e-9 * 1e4);    // Eq. (21)
    }
  }
  EXPECT_EQ(checked, 9);
  // Eq. (19) fit is exact for a uniform strain at every particle, boundary ones included,
  // only if D and R are exact there too; at the corner they are not (n_i normalisation).
}

// Quadratic field: the interior force equals the exact ∇·σ (Eqs. 14, 17 are exact
// for quadratics on a full symmetric neighbourhood when D, R are exact linears).
TEST(SpringModel, QuadraticFieldGivesExactDivergenceOfStress) {
  const double l0 = 0.2;
  const int n = 15;
  const auto p = test::lattice(n, n, l0);
  const Bonds b = test::lattice_bonds(p, l0, 3.0);
  const double a = 1e-3, c = 2e-3;  // u = (a x², c x y)
  std::vector<Vec2> u(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) u[k] = {a * p[k].x * p[k].x, c * p[k].x * p[k].y};
  std::vector<Lame> lame(p.size(), lame_constants(1.0, 0.25, Plane::stress));
  std::vector<double> D(p.size()), R(p.size());
  divergence_rotation(b, u, D, R);
  std::vector<Vec2> F(p.size());
  internal_force(b, lame, u, D, R, {}, F);
  const Lame L = lame[0];
  // ∇·σ = μ∇²u + (λ+μ)∇(∇·u): ∇²u = (2a, 0), ∇·u = 2a x + c x  -> ∇ = (2a + c, 0).
  const double fx = L.mu * 2 * a + (L.lambda + L.mu) * (2 * a + c);
  const double fy = 0.0 + (L.lambda + L.mu) * 0.0;
  // D and R are exact only where their own neighbours are full: 6 l0 from the edges.
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double lo = 6 * l0 - 1e-9, hi = (n - 7) * l0 + 1e-9;
    if (p[k].x < lo || p[k].x > hi || p[k].y < lo || p[k].y > hi) continue;
    EXPECT_NEAR(F[k].x, fx, 1e-9);  // rounding only (values ~1e-3)
    EXPECT_NEAR(F[k].y, fy, 1e-9);
  }
}

// The assembled matrix is the literal Eq. (17): A u = −F(u) for any u, and symmetric.
TEST(SpringSystem, MatrixEqualsLiteralEquationsAndIsSymmetric) {
  const double l0 = 0.5;
  const auto p = test::lattice(9, 6, l0);
  const Bonds b = test::lattice_bonds(p, l0, 3.0, {CrackSegment{{2.1, -1.0}, {2.1, 1.3}}});
  std::vector<Lame> lame(p.size(), lame_constants(2.0, 0.3, Plane::stress));
  for (std::size_t k = 0; k < p.size(); k += 3) lame[k] = lame_constants(3.0, 0.2, Plane::strain);
  const SparseMatrixD A = assemble_spring_matrix(b, lame, {});
  std::vector<Vec2> u(p.size());
  for (std::size_t k = 0; k < p.size(); ++k)
    u[k] = {std::sin(1.3 * k + 0.2), std::cos(0.7 * k * k + 0.1)};
  std::vector<double> D(p.size()), R(p.size());
  divergence_rotation(b, u, D, R);
  std::vector<Vec2> F(p.size());
  internal_force(b, lame, u, D, R, {}, F);
  Eigen::VectorXd x(2 * p.size());
  for (std::size_t k = 0; k < p.size(); ++k) { x[2 * k] = u[k].x; x[2 * k + 1] = u[k].y; }
  const Eigen::VectorXd Ax = A * x;
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_NEAR(Ax[2 * k], -F[k].x, 1e-10);  // rounding only (entries ~10)
    EXPECT_NEAR(Ax[2 * k + 1], -F[k].y, 1e-10);
  }
  const SparseMatrixD AT = A.transpose();
  EXPECT_LT((A - AT).norm(), 1e-12 * A.norm());  // symmetric up to rounding
}

}  // namespace
}  // namespace mpsfsi
