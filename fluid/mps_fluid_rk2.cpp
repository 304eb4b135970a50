// MpsFluid: the two-stage Runge-Kutta option of the whole MPS step
// (`integrator: rk2 | rk2_ssp`, docs/fluid.md "Runge-Kutta option"). The
// paper ran its breakwater (§6.2) "using Runge-Kutta scheme" without saying
// which; these are the two classic two-stage, second-order ones.
//
// Let Phi_dt be one semi-implicit MPS step (MpsFluid::advance: explicit part,
// prediction, PPE, correction) and (x^n, u^n) the fluid particles' state.
//   stage 1: (x1, u1) = Phi_dt(x^n, u^n) from t^n (walls at t^n + dt),
//   stage 2: (x2, u2) = Phi_dt(x1, u1)   from t^n + dt (walls at t^n + 2 dt).
// The stage accelerations are A1 = (u1 - u^n)/dt, A2 = (u2 - u1)/dt (all the
// step's forces: pressure, viscosity, body force, collision).
//   rk2 (Heun 1900; e.g. Hairer, Norsett & Wanner, Solving ODEs I, §II.1,
//   the trapezoidal "improved Euler" tableau with c2 = 1, b = (1/2, 1/2)):
//     u^{n+1} = u^n + dt (A1 + A2)/2 = (u^n + u2)/2,
//     x^{n+1} = x^n + dt (u^n + u1)/2 + (d1 + d2)/2,
//   i.e. Heun on x' = u, u' = A with the stage-1 state taken as the MPS
//   step's output (u1 = u^n + dt A1 exactly as Heun's; x1 = x^n + dt u1
//   differs from Heun's x^n + dt u^n by dt^2 A1, which keeps the second
//   order). d_s = x_{s+1} - x_s - dt u_{s+1} is the stage's position-only
//   correction (the optional density shift; 0 without it). Exact for a
//   constant acceleration: x^{n+1} = x^n + dt u^n + g dt^2/2.
//   rk2_ssp (Shu & Osher 1988, J. Comput. Phys. 77, 439, Eq. 2.15, the
//   strong-stability-preserving RK2):
//     (x^{n+1}, u^{n+1}) = ((x^n, u^n) + (x2, u2))/2.
//   This is Heun's method when Phi is a forward-Euler step; MPS's Phi is the
//   semi-implicit (symplectic) Euler x += dt u_new, for which the averaged
//   position keeps a first-order error: g t dt in free fall, twice euler's
//   g t dt/2 (x^{n+1} = x^n + dt u^n + 3/2 g dt^2; tests/fluid/rk2_test.cpp).
// Both: the PPE is solved twice per step (once per stage; the shift solve
// too when enabled), stage 2 warm-started from stage 1's pressure; the
// pressure field after the step is (p1 + p2)/2 (the pressure that gives the
// averaged acceleration; it warm-starts the next step), and so is the walls'
// fluid_force. Moving walls are at
// their t^n + 2 dt position during stage 2 and are put back to their t^n + dt
// position and mean velocity over [t^n, t^n + dt] after it. The neighbour
// lists are rebuilt at x^{n+1} after the combination (the next step's
// explicit part uses them; an euler step's lists are at its prediction), and
// number density and free-surface flags are recomputed there, so that the
// outputs describe the state at t^{n+1}. Nothing of the stages survives the
// step except the pressure and fluid_force fields and the lists (built at list_positions_ =
// x^{n+1}), so a checkpoint (taken between steps) restarts bitwise.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "common/operators.hpp"
#include "fluid/mps_fluid.hpp"
#include "fluid/wall_crossing.hpp"

namespace mpsfsi {

namespace {

// Stage 2 runs at t^n + dt (ctx.time names the stage's start in move_walls
// and in messages); restored on every exit.
struct TimeShift {
  RunContext& ctx;
  double t0;
  TimeShift(RunContext& c, double dt) : ctx(c), t0(c.time) { ctx.time = t0 + dt; }
  ~TimeShift() { ctx.time = t0; }
  TimeShift(const TimeShift&) = delete;
  TimeShift& operator=(const TimeShift&) = delete;
};

}  // namespace

void MpsFluid::rk2_step(RunContext& ctx, double dt, FluidStepRecord& rec) {
  ParticleStore& ps = ctx.particles;
  const std::size_t n = ps.size();
  {
    auto pos = ps.position();
    auto u = ps.field<Vec2>("velocity");
    rk_x0_.assign(pos.begin(), pos.end());
    rk_u0_.assign(u.begin(), u.end());
  }
  advance(ctx, dt, rec);  // stage 1
  {
    auto pos = ps.position();
    auto u = ps.field<Vec2>("velocity");
    auto p = ps.field<double>("pressure");
    rk_x1_.assign(pos.begin(), pos.end());
    rk_u1_.assign(u.begin(), u.end());
    rk_p1_.assign(p.begin(), p.end());
    auto f = ps.field<Vec2>("fluid_force");
    rk_f1_.assign(f.begin(), f.end());
  }
  FluidStepRecord r2;
  {
    TimeShift shift(ctx, dt);
    advance(ctx, dt, r2);  // stage 2
  }
  auto pos = ps.position();
  auto u = ps.field<Vec2>("velocity");
  auto p = ps.field<double>("pressure");
  auto force = ps.field<Vec2>("fluid_force");
  const bool heun = cfg_.integrator == FluidIntegrator::rk2;
  const bool shifted = cfg_.shift;
  const auto m = static_cast<std::ptrdiff_t>(n);
  double umax2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : umax2)
  for (std::ptrdiff_t ii = 0; ii < m; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    p[i] = 0.5 * (rk_p1_[i] + p[i]);
    force[i] = 0.5 * (rk_f1_[i] + force[i]);  // the mean of the stages' impulses, as u^{n+1}
    if (role_[i] != Role::fluid) continue;
    const Vec2 x0 = rk_x0_[i], u0 = rk_u0_[i], x1 = rk_x1_[i], u1 = rk_u1_[i];
    const Vec2 x2 = pos[i], u2 = u[i];
    if (heun) {
      Vec2 x = x0 + 0.5 * dt * (u0 + u1);
      if (shifted) x += 0.5 * ((x1 - x0 - dt * u1) + (x2 - x1 - dt * u2));
      pos[i] = x;
    } else {
      pos[i] = 0.5 * (x0 + x2);
    }
    u[i] = 0.5 * (u0 + u2);
    umax2 = std::max(umax2, norm2(u[i]));
  }
  // Walls back to t^n + dt (stage 2 left them at t^n + 2 dt).
  move_walls(ctx, ctx.time + dt, dt);
  {
    auto t = ctx.timers.scope("neighbours");
    ctx.neighbours.rebuild(pos);
    list_positions_.assign(pos.begin(), pos.end());
  }
  {
    auto t = ctx.timers.scope("explicit");
    const NeighbourList& nd = ctx.neighbours.list(h_n_);
    auto nd_field = ps.field<double>("number_density");
    number_density(nd, nd_field, cfg_.weight_cap * l0_);
    detect_free_surface(nd, role_, nd_field, cfg_.beta, n0_n_, cfg_.surface_count_ratio * lattice_neighbours_n_,
                        ps.field<std::uint8_t>("free_surface"));
  }
  check_wall_crossing(ctx, dt);
  // One record per step: both stages' solver work.
  rec.iterations += r2.iterations;
  rec.residual = std::max(rec.residual, r2.residual);
  rec.converged = rec.converged && r2.converged;
  rec.unknowns = std::max(rec.unknowns, r2.unknowns);
  rec.surface = r2.surface;
  rec.collisions += r2.collisions;
  rec.courant = dt * std::sqrt(umax2) / l0_;
}

}  // namespace mpsfsi
