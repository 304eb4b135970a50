// cases/wave_tank: the piston wave maker moves the wall region as Eq. (36)
// says, and (issue 4) the wave height at the gauge against linear piston
// wave-maker theory (refdata README), with the case's stability options.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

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

TEST(WaveTankCase, WaveHeightWithinTenPercentOfLinearTheory) {
  // The whole case (t = 4 s, ~3 750 fluid particles: the longest fluid test,
  // ~50 s on 1 core). The check compares max - min of the gauge in the
  // window [2.6, 4.0] s with H = S 2 (cosh 2kh - 1)/(sinh 2kh + 2kh).
  test::CaseRun run("cases/wave_tank/scene.yaml");
  run.run_to(run.scene.time.end);
  std::vector<Check> checks;
  run.fluid->checks(*run.ctx, checks);
  const Check* wave = nullptr;
  for (const auto& c : checks) {
    if (c.name == "fluid.wave.height") wave = &c;
    std::printf("check %s measured %.5g reference %.5g (%s)\n", c.name.c_str(), c.measured, c.reference,
                c.note.c_str());
  }
  ASSERT_NE(wave, nullptr);
  for (const auto& c : checks) {
    if (c.name != "fluid.wave.height") {
      EXPECT_TRUE(c.pass) << c.name << " measured " << c.measured;  // a clean run
    }
  }
  // Issue 4: within 10% of linear wave-maker theory (measured 5.3%; 5.9% at
  // dt = 1.5 ms, 4.9-9.2% over the hyperviscosity values tried, docs/fluid.md).
  EXPECT_LT(std::abs(wave->measured - wave->reference), 0.10 * wave->reference);
}

}  // namespace
}  // namespace mpsfsi
