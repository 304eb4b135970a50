// The integrator option of the fluid step (fluid/mps_fluid_rk2.cpp): free fall
// with known answers for euler, rk2 (Heun) and rk2_ssp, moving walls at the
// end of an rk2 step, and a bitwise restart of an rk2 run.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/checkpoint/checkpoint.hpp"
#include "common/scene/scene_spec.hpp"
#include "fluid/moving_wall.hpp"
#include "fluid/mps_fluid.hpp"
#include "fluid/register_fluid.hpp"
#include "tests/fluid/case_runner.hpp"

namespace mpsfsi {
namespace {

// A 6 x 6 block of water with no walls, released at rest with gravity g.
// Every particle has the same velocity at every step, so the viscous term
// vanishes exactly, the block translates rigidly (n* = n0 inside up to
// rounding, p = 0 on its surface), and the PPE gives pressure at rounding
// level only: the motion is free fall.
std::string free_fall(const std::string& integrator) {
  return "name: ff\nspacing: 0.01\ndomain: {min: [-1, -1], max: [1, 1]}\nbody_force: [0, -9.81]\n"
         "time: {end: 0.1, dt: 0.002}\nmaterials: {water: {type: fluid, density: 1000, viscosity: 1.0e-6}}\n"
         "regions:\n"
         "  - {name: water, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [0.05, 0.05]}\n"
         "physics:\n  - fluid: {integrator: " +
         integrator + "}\n";
}

struct Fall {
  double y_error = 0.0;  // max over particles of |y - y_exact|, m
  double v_error = 0.0;  // max over particles of |u_y - g t|, m/s
  double x_drift = 0.0;  // max |x - x0|, m
};

Fall run_free_fall(const std::string& integrator, int steps) {
  const SceneSpec spec = parse_scene(free_fall(integrator), "ff.yaml");
  ParticleStore ps;
  build_particles(spec, ps);
  MpsFluid fluid(read_fluid_config(spec.physics.at(0), spec), spec);
  NeighbourSearch ns;
  PhaseTimers timers;
  RunContext ctx{spec, ps, ns, timers, {}, 0.0, 0};
  fluid.setup(ctx);
  const std::vector<Vec2> x0(ps.position().begin(), ps.position().end());
  const double dt = spec.time.dt;
  for (int k = 0; k < steps; ++k) {
    fluid.step(ctx, dt);
    ctx.time += dt;
    ++ctx.step;
  }
  const double t = ctx.time, g = -9.81;
  Fall f;
  auto pos = ps.position();
  auto u = ps.field<Vec2>("velocity");
  for (std::size_t i = 0; i < ps.size(); ++i) {
    f.y_error = std::max(f.y_error, std::abs(pos[i].y - (x0[i].y + 0.5 * g * t * t)));
    f.v_error = std::max(f.v_error, std::abs(u[i].y - g * t));
    f.x_drift = std::max(f.x_drift, std::abs(pos[i].x - x0[i].x));
  }
  return f;
}

// Rounding bound: 50 steps of sums of O(0.1 m) positions and O(1 m/s)
// velocities (1e-16 relative each), plus the rounding-level pressure
// (rho/dt^2 * 1e-15 ~ 1e-6 Pa, i.e. dt/rho * grad p ~ 1e-10 m/s per step).
constexpr double kRound = 1e-9;

TEST(FluidIntegrator, HeunIsExactForFreeFall) {
  // rk2: u^{n+1} = u^n + g dt, x^{n+1} = x^n + dt (u^n + u^n + g dt)/2 =
  // x^n + dt u^n + g dt^2/2: the exact parabola at every step.
  const Fall f = run_free_fall("rk2", 50);
  EXPECT_LT(f.y_error, kRound);
  EXPECT_LT(f.v_error, kRound);
  EXPECT_LT(f.x_drift, kRound);
}

TEST(FluidIntegrator, HeunWithTheDensityShiftIsStillExactForFreeFall) {
  // The shift's position-only corrections d_s enter x^{n+1} as their mean; in
  // free fall the shift PPE's source (n* - n0) is at rounding level, so the
  // parabola must come out as without it.
  const Fall f = run_free_fall("rk2, shift: true", 50);
  EXPECT_LT(f.y_error, kRound);
  EXPECT_LT(f.v_error, kRound);
}

TEST(FluidIntegrator, EulerHasTheFirstOrderErrorOfSymplecticEuler) {
  // euler: u^{n+1} = u^n + g dt, x^{n+1} = x^n + dt u^{n+1}, so after N steps
  // x = x0 + g dt^2 N (N + 1)/2 = exact + g t dt/2 (t = N dt): 9.81 * 0.1 *
  // 0.002 / 2 = 9.81e-4 m below the parabola.
  const Fall f = run_free_fall("euler", 50);
  EXPECT_NEAR(f.y_error, 9.81 * 0.1 * 0.002 / 2.0, kRound);
  EXPECT_LT(f.v_error, kRound);  // the velocity is exact for constant acceleration
}

TEST(FluidIntegrator, SspAverageHasTwiceEulersPositionError) {
  // rk2_ssp: x1 = x^n + dt u^n + g dt^2, x2 = x1 + dt (u^n + 2 g dt) =
  // x^n + 2 dt u^n + 3 g dt^2, so (x^n + x2)/2 = x^n + dt u^n + 3/2 g dt^2
  // and u^{n+1} = u^n + g dt: after N steps x = exact + g dt^2 N = exact +
  // g t dt (9.81 * 0.1 * 0.002 = 1.962e-3 m), twice euler's error.
  const Fall f = run_free_fall("rk2_ssp", 50);
  EXPECT_NEAR(f.y_error, 9.81 * 0.1 * 0.002, kRound);
  EXPECT_LT(f.v_error, kRound);
}

TEST(FluidIntegrator, PistonIsAtItsEndOfStepPositionAfterAnRk2Step) {
  // Stage 2 moves the walls to t + 2 dt; the step must leave them at
  // A(t + dt) (Eq. 36) with the mean velocity over the step, as euler does.
  test::CaseRun run("cases/wave_tank/scene.yaml", {"physics.fluid.integrator=rk2"});
  MovingWallConfig mw = run.fluid->config().moving_walls.at(0);
  run.ctx->time = 1.5;  // past the ramp: a displacement of the order of A0
  const double dt = run.scene.time.dt;
  run.fluid->step(*run.ctx, dt);
  const double a = piston_displacement(mw, 1.5 + dt);
  const double v = (a - piston_displacement(mw, 1.5)) / dt;
  auto pos = run.particles.position();
  auto u = run.particles.field<Vec2>("velocity");
  auto x0 = run.particles.field<Vec2>("fluid_wall_origin");
  auto region = run.particles.field<std::int32_t>("region");
  auto kind = run.particles.kind();
  std::size_t moved = 0;
  for (std::size_t i = 0; i < run.particles.size(); ++i) {
    if (region[i] != mw.region_index || kind[i] == Kind::fluid) continue;
    ++moved;
    // The same expression as move_walls (bitwise equal is expected; 1e-15 m
    // allows a different rounding order).
    EXPECT_NEAR(pos[i].x, x0[i].x + a, 1e-15);
    EXPECT_NEAR(u[i].x, v, 1e-12);
  }
  EXPECT_GT(moved, 0u);
}

TEST(FluidIntegrator, Rk2RestartReproducesTheRunExactly) {
  // State lives only at full steps: a run saved after 3 rk2 steps and
  // continued in a fresh module equals the uninterrupted one bit for bit.
  const std::vector<std::string> set = {"physics.fluid.integrator=rk2"};
  test::CaseRun a("cases/wave_tank/scene.yaml", set);
  a.steps(3);
  const std::string state = test::state_blob(*a.fluid);
  test::CaseRun b("cases/wave_tank/scene.yaml", set);
  test::restore_into(a, state, b);
  a.steps(3);
  b.steps(3);
  const auto fa = capture_fields(a.particles), fb = capture_fields(b.particles);
  ASSERT_EQ(fa.size(), fb.size());
  for (std::size_t k = 0; k < fa.size(); ++k)
    EXPECT_TRUE(fa[k].bytes == fb[k].bytes) << "field " << fa[k].name;  // bitwise: no tolerance
  EXPECT_EQ(test::state_blob(*a.fluid), test::state_blob(*b.fluid));
  ASSERT_EQ(a.fluid->records().size(), 6u);  // one record per step, not per stage
}

}  // namespace
}  // namespace mpsfsi
