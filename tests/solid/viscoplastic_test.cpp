// Unit tests of the visco-plastic update, Eqs. (25)-(29), on cases with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "solid/solid_model.hpp"
#include "solid_test_util.hpp"

namespace mpsfsi {
namespace {

TEST(Viscoplastic, UniaxialStressGivesThePapersLaw) {
  // σ_yy = 30 > σ_Y = 20, H = 0: Eq. (28) Δε = dt γ (σ − σ_Y) along the load, and the
  // deviatoric flow contracts the other two directions by half of it.
  const ViscoPlastic m{20.0, 1e-3, 0.0};
  bool y = false;
  const Sym2 d = viscoplastic_increment(Sym2{0.0, 30.0, 0.0}, 0.0, m, 0.05, Plane::stress, 0.0, &y);
  EXPECT_TRUE(y);
  EXPECT_NEAR(d.yy, 0.05 * 1e-3 * 10.0, 1e-18);  // closed form; rounding only
  EXPECT_NEAR(d.xx, -0.5 * 0.05 * 1e-3 * 10.0, 1e-18);
  EXPECT_NEAR(d.xy, 0.0, 1e-18);
  EXPECT_NEAR(equivalent_strain(d), 0.05 * 1e-3 * 10.0, 1e-15);  // ε_eq of a uniaxial flow is ε_yy
}

TEST(Viscoplastic, HardeningUsesTheImplicitUpdateOfEq27) {
  // Eq. (27): (ε − ε_old)/dt = γ(σ − σ_Y − H (ε + ε_old)/2) -> ε = (ε_old(1 − dtγH/2) + dtγ(σ − σ_Y))/(1 + dtγH/2).
  const ViscoPlastic m{20.0, 1e-3, 500.0};
  const double dt = 2.0, eo = 0.004, s = 30.0;
  const Sym2 d = viscoplastic_increment(Sym2{s, 0.0, 0.0}, eo, m, dt, Plane::stress, 0.0, nullptr);
  const double e_new = (eo * (1 - 0.5 * dt * 1e-3 * 500.0) + dt * 1e-3 * (s - 20.0)) / (1 + 0.5 * dt * 1e-3 * 500.0);
  EXPECT_NEAR(d.xx, e_new - eo, 1e-15);  // rounding only
}

TEST(Viscoplastic, PureShearAndBelowYield) {
  const ViscoPlastic m{10.0, 2e-3, 0.0};
  bool y = true;
  // Below yield: σ_eq = sqrt(3) · 5 = 8.66 < 10 -> nothing.
  Sym2 d = viscoplastic_increment(Sym2{0.0, 0.0, 5.0}, 0.0, m, 1.0, Plane::stress, 0.3, &y);
  EXPECT_FALSE(y);
  EXPECT_EQ(d.xy, 0.0);
  // Pure shear τ = 10: σ_eq = 10 sqrt(3); Δε_xy = 3/2 τ/σ_eq · dtγ(σ_eq − σ_Y).
  d = viscoplastic_increment(Sym2{0.0, 0.0, 10.0}, 0.0, m, 1.0, Plane::stress, 0.3, &y);
  const double seq = 10.0 * std::sqrt(3.0);
  EXPECT_TRUE(y);
  EXPECT_NEAR(d.xy, 1.5 * 10.0 / seq * 2e-3 * (seq - 10.0), 1e-15);
  EXPECT_NEAR(d.xx, 0.0, 1e-18);
}

// A uniform visco-plastic strain is compatible: with u = ε_vp x every bond strain equals
// its visco-plastic part, so the pair stresses and Eq. (17) forces vanish (at particles
// whose neighbours have full neighbourhoods, 6 l0 from the edges, where D and R are exact).
TEST(Viscoplastic, UniformEigenstrainIsStressFree) {
  const double l0 = 0.5;
  const int nn = 15;
  const auto p = test::lattice(nn, nn, l0);
  const Bonds b = test::lattice_bonds(p, l0, 3.0);
  const std::size_t n = p.size();
  const Sym2 e{1e-3, -4e-4, 2e-4};
  std::vector<Vec2> u(n);
  for (std::size_t k = 0; k < n; ++k) u[k] = {e.xx * p[k].x + e.xy * p[k].y, e.xy * p[k].x + e.yy * p[k].y};
  std::vector<double> D(n), R(n);
  divergence_rotation(b, u, D, R);
  std::vector<Sym2> eig(n, e);
  std::vector<Lame> lame(n, lame_constants(100.0, 0.3, Plane::stress));
  std::vector<Vec2> F(n);
  internal_force(b, lame, u, D, R, eig, F);
  int checked = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double lo = 6 * l0 - 1e-9, hi = (nn - 7) * l0 + 1e-9;
    if (p[k].x < lo || p[k].x > hi || p[k].y < lo || p[k].y > hi) continue;
    ++checked;
    EXPECT_NEAR(F[k].x, 0.0, 1e-12);  // rounding only (terms ~1e-1)
    EXPECT_NEAR(F[k].y, 0.0, 1e-12);
  }
  EXPECT_EQ(checked, 9);
}

}  // namespace
}  // namespace mpsfsi
