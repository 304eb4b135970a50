// The fluid's `weight_cap` (docs/fluid.md, "Robustness through impacts"): a
// pair nearer than r_cap counts as at r_cap in the number density (Eq. 7) and
// in the pressure gradients (Eq. 11 and its gradient-corrected form).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/kernel.hpp"
#include "common/operators.hpp"
#include "fluid/mps_kernels.hpp"
#include "tests/fluid/fluid_test_util.hpp"

namespace mpsfsi {
namespace {

using test::at;
using test::lattice;
using test::list_for;

constexpr double l0 = 0.01;
constexpr double re = 2.1 * l0;

// A full 11 x 11 lattice and one more particle 0.2 l0 to the right of the
// centre particle c, the pair that the cap is for.
struct NearPair {
  std::vector<Vec2> pos = lattice(11, 11, l0);
  std::size_t c = at(5, 5, 11);
  std::size_t extra = 0;
  NearPair() {
    pos.push_back(pos[c] + Vec2{0.2 * l0, 0.0});
    extra = pos.size() - 1;
  }
};

TEST(WeightCap, NumberDensityCountsANearPairAsAtTheCap) {
  const NearPair s;
  const auto nl = list_for(s.pos, re);
  const auto n0 = square_lattice_constants(l0, re).n0;
  std::vector<double> plain(s.pos.size()), capped(s.pos.size());
  number_density(nl, plain);
  number_density(nl, capped, 0.5 * l0);
  // Without the cap the extra particle adds w(0.2 l0) = 9.5 to the lattice's n0;
  // with it, w(0.5 l0) = 3.2 (Eq. 6). Tolerance: rounding of the lattice sum.
  EXPECT_NEAR(plain[s.c], n0 + weight(0.2 * l0, re), 1e-12 * n0);
  EXPECT_NEAR(capped[s.c], n0 + weight(0.5 * l0, re), 1e-12 * n0);
  // Every particle with no pair nearer than the cap keeps the same bits.
  for (std::size_t i = 0; i < s.pos.size(); ++i) {
    if (i == s.c || i == s.extra) continue;
    EXPECT_EQ(capped[i], plain[i]) << i;
  }
}

TEST(WeightCap, PressureGradientOfANearPairAsIfAtTheCap) {
  // Two fluid particles alone, 0.2 l0 apart along x, p = 0 and 1000 Pa. Eq. (11)
  // with p^ = 0: d/n0 * 1000 * w(r)/r along +x, r = 0.2 l0 without the cap and
  // 0.5 l0 with it (the factor 9.5 / 0.2 against 3.2 / 0.5: 7.4x smaller).
  const std::vector<Vec2> pos{{0.0, 0.0}, {0.2 * l0, 0.0}};
  const std::vector<Role> role(2, Role::fluid);
  const std::vector<double> p{0.0, 1000.0};
  const auto nl = list_for(pos, re);
  const double n0 = square_lattice_constants(l0, re).n0;
  std::vector<Vec2> plain(2), capped(2);
  pressure_gradient(nl, role, pos, p, n0, plain);
  pressure_gradient(nl, role, pos, p, n0, capped, 0.5 * l0);
  const double expect_plain = 2.0 / n0 * 1000.0 * weight(0.2 * l0, re) / (0.2 * l0);
  const double expect_capped = 2.0 / n0 * 1000.0 * weight(0.5 * l0, re) / (0.5 * l0);
  EXPECT_NEAR(plain[0].x, expect_plain, 1e-12 * expect_plain);  // rounding only
  EXPECT_NEAR(capped[0].x, expect_capped, 1e-12 * expect_capped);
  EXPECT_EQ(capped[0].y, 0.0);
  // The gradient-corrected form falls back to the plain sum for a lone pair
  // (its matrix is singular), so it gives the same capped value.
  std::vector<Vec2> gc(2);
  pressure_gradient_corrected(nl, role, pos, p, n0, true, gc, 0.5 * l0);
  EXPECT_NEAR(gc[0].x, expect_capped, 1e-12 * expect_capped);
}

TEST(WeightCap, CorrectedGradientStaysExactForALinearFieldWithANearPair) {
  // The gc gradient (q_i = p_i) is exact for a linear field on any arrangement
  // because its matrix uses the same pair factors as its sum; a capped pair
  // keeps that. The near pair's own particle c is the one tested.
  const NearPair s;
  const std::vector<Role> role(s.pos.size(), Role::fluid);
  const auto nl = list_for(s.pos, re);
  const double n0 = square_lattice_constants(l0, re).n0;
  const Vec2 a{300.0, -9810.0};
  std::vector<double> p(s.pos.size());
  for (std::size_t i = 0; i < s.pos.size(); ++i) p[i] = 5000.0 + dot(a, s.pos[i]);
  std::vector<Vec2> g(s.pos.size());
  pressure_gradient_corrected(nl, role, s.pos, p, n0, false, g, 0.5 * l0);
  EXPECT_NEAR(g[s.c].x, a.x, 1e-9 * norm(a));  // rounding of the 2x2 solve
  EXPECT_NEAR(g[s.c].y, a.y, 1e-9 * norm(a));
}

TEST(WeightCap, PairsBeyondTheCapGiveTheSameBits) {
  // A lattice moved by up to 0.1 l0 has no pair nearer than 0.8 l0: the cap at
  // 0.5 l0 must not change a bit of either gradient or of the number density.
  const test::LatticeTank t = test::lattice_tank(13, l0);
  const auto nl = list_for(t.pos, re);
  const double n0 = square_lattice_constants(l0, re).n0;
  std::vector<double> p(t.pos.size());
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = 1000.0 * std::sin(37.0 * t.pos[i].x + 11.0 * t.pos[i].y);
  std::vector<Vec2> a(p.size()), b(p.size());
  pressure_gradient(nl, t.role, t.pos, p, n0, a);
  pressure_gradient(nl, t.role, t.pos, p, n0, b, 0.5 * l0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x) << i;
    EXPECT_EQ(a[i].y, b[i].y) << i;
  }
  pressure_gradient_corrected(nl, t.role, t.pos, p, n0, true, a);
  pressure_gradient_corrected(nl, t.role, t.pos, p, n0, true, b, 0.5 * l0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x) << i;
    EXPECT_EQ(a[i].y, b[i].y) << i;
  }
  std::vector<double> n1(p.size()), n2(p.size());
  number_density(nl, n1);
  number_density(nl, n2, 0.5 * l0);
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(n1[i], n2[i]) << i;
}

}  // namespace
}  // namespace mpsfsi
