// cases/wave_tank: the piston wave maker moves the wall region as Eq. (36)
// says. (The wave-height validation is a known gap, docs/fluid.md: the run
// diverges at t = 1.76 s before the measuring window; it is not run here.)
#include <gtest/gtest.h>

#include <cmath>

#include "fluid/moving_wall.hpp"
#include "tests/fluid/case_runner.hpp"

namespace mpsfsi {
namespace {

TEST(WaveTankCase, PistonFollowsEq36AndPushesTheWater) {
  test::CaseRun run("cases/wave_tank/scene.yaml");
  const auto& mw = run.fluid->config().moving_walls.at(0);
  const int piston = run.scene.region_index("piston");
  ASSERT_EQ(mw.region_index, piston);
  run.run_to(0.2);
  const double t = run.ctx->time;
  const double a = piston_displacement(mw, t);
  auto pos = run.particles.position();
  auto x0 = run.particles.field<Vec2>("fluid_wall_origin");
  auto u = run.particles.field<Vec2>("velocity");
  auto region = run.particles.field<std::int32_t>("region");
  auto kind = run.particles.kind();
  int moved = 0;
  double fluid_ux = 0.0;
  int near = 0;
  for (std::size_t i = 0; i < run.particles.size(); ++i) {
    if (region[i] == piston && kind[i] != Kind::fluid) {
      EXPECT_NEAR(pos[i].x - x0[i].x, a, 1e-12);  // prescribed, only rounding
      EXPECT_EQ(pos[i].y, x0[i].y);               // the stroke is along x only, exact
      ++moved;
    }
    if (kind[i] == Kind::fluid && pos[i].x < 0.05) { fluid_ux += u[i].x; ++near; }
  }
  EXPECT_GT(moved, 0);
  EXPECT_GT(a, 0.0);  // ramped sin: A(0.2 s) = 0.2 * A0 sin(0.4 pi) > 0
  // The piston moves into the water at dA/dt > 0 (t = 0.2 s < T/4): the water
  // next to it must move the same way on average.
  ASSERT_GT(near, 0);
  EXPECT_GT(fluid_ux / near, 0.0);
}

}  // namespace
}  // namespace mpsfsi
