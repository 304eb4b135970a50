// wall_pressure_force (fluid/mps_kernels.hpp): the force of the fluid's
// pressure on wall particles, summed over a wall, against the pressure
// integral on the square lattice: a flat wall under a uniform pressure, and a
// tank of water at rest (linear pressure continued into the walls).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/kernel.hpp"
#include "tests/fluid/fluid_test_util.hpp"

namespace mpsfsi {
namespace {

constexpr double l0 = 0.01;  // m

// A lattice x = -4 .. nx + 3, y = -4 .. ny - 1 (spacings): fluid where
// 0 <= x < nx and y >= 0, two wall layers around it (left, right, bottom,
// corners included), dummies beyond (not in the pressure set), as the scene
// builder lays out a tank with layers: 2, dummy_layers: 2.
struct Tank {
  std::vector<Vec2> pos;
  std::vector<Role> role;
  std::vector<int> x, y;  // lattice indices
};
Tank tank(int nx, int ny) {
  Tank t;
  for (int b = -4; b < ny; ++b)
    for (int a = -4; a < nx + 4; ++a) {
      const bool fluid = a >= 0 && a < nx && b >= 0;
      const bool wall = !fluid && a >= -2 && a < nx + 2 && b >= -2;
      t.pos.push_back({a * l0, b * l0});
      t.role.push_back(fluid ? Role::fluid : wall ? Role::wall : Role::dummy);
      t.x.push_back(a);
      t.y.push_back(b);
    }
  return t;
}

std::vector<Vec2> forces(const Tank& t, const std::vector<double>& p, double re) {
  const auto nl = test::list_for(t.pos, re);
  const auto c = square_lattice_constants(l0, re);
  std::vector<Vec2> f(t.pos.size());
  wall_pressure_force(nl, t.role, t.pos, p, c.n0, 0.5 * l0, l0 * l0, f);
  return f;
}

TEST(WallPressureForce, UniformPressureOnAFlatWallIsPressureTimesLength) {
  const int nx = 30, ny = 8;
  const Tank t = tank(nx, ny);
  const double p0 = 1234.5;  // Pa
  const std::vector<double> p(t.pos.size(), p0);
  const auto f = forces(t, p, 2.1 * l0);
  // The floor under columns 8 .. 21, far from the side walls: both layers.
  Vec2 floor{};
  for (std::size_t i = 0; i < t.pos.size(); ++i) {
    if (t.role[i] != Role::fluid && t.role[i] != Role::wall) {
      EXPECT_EQ(f[i].x, 0.0);  // dummies get none
    }
    if (t.role[i] == Role::fluid) {
      EXPECT_EQ(norm(f[i]), 0.0);  // nor does the fluid
    }
    if (t.role[i] == Role::wall && t.y[i] < 0 && t.x[i] >= 8 && t.x[i] <= 21) floor += f[i];
  }
  // p per unit length (sum_{b >= 1} b^2 w / r^2 = n0 / (2d) per column, times
  // the pair's 2 p): 14 columns of l0, downwards. Rounding only (lattice sums).
  EXPECT_NEAR(floor.y, -p0 * 14 * l0, 1e-12 * p0);
  EXPECT_NEAR(floor.x, 0.0, 1e-12 * p0);
}

TEST(WallPressureForce, WaterAtRestPushesTheWallWithHalfRhoGHSquared) {
  // p = rho g (y_s - y) in the fluid and continued into the walls, y_s half a
  // spacing above the top row; the water fills [-l0/2, nx l0 - l0/2] x
  // [-l0/2, y_s], depth H = ny l0 from the bed surface.
  const int nx = 21, ny = 21;
  const Tank t = tank(nx, ny);
  const double rho = 1000.0, g = 9.81, ys = (ny - 0.5) * l0, H = ny * l0;
  std::vector<double> p(t.pos.size());
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = std::max(rho * g * (ys - t.pos[i].y), 0.0);
  for (const double re : {2.1 * l0, 2.5 * l0}) {
    const auto f = forces(t, p, re);
    Vec2 left{}, all{};
    for (std::size_t i = 0; i < f.size(); ++i) {
      all += f[i];
      if (t.x[i] < 0) left += f[i];  // the left wall and its corner
    }
    // Tolerance 1e-3: the top row's neighbourhoods are cut off by the free
    // surface, where the pressure is half a spacing's rho g l0 / 2 (measured
    // 1.7e-4 of the weight at re = 2.1 l0).
    const double half_rho_g_h2 = 0.5 * rho * g * H * H, weight = rho * g * nx * l0 * H;
    EXPECT_NEAR(left.x, -half_rho_g_h2, 1e-3 * half_rho_g_h2) << "re " << re / l0;
    EXPECT_NEAR(all.y, -weight, 1e-3 * weight) << "re " << re / l0;
    EXPECT_NEAR(all.x, 0.0, 1e-9 * weight) << "re " << re / l0;  // left and right cancel
  }
}

}  // namespace
}  // namespace mpsfsi
