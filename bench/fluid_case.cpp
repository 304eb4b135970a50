// Runs a fluid case scene directly (no CLI) and prints what the issue-4 checks
// look at: kinetic energy over time, PPE iterations, and the fluid checks.
//   bench_fluid_case SCENE [key.path=value ...]
// e.g. bench_fluid_case cases/hydrostatic/scene.yaml physics.fluid.relaxation=1.0
// Used to measure the settings documented in docs/fluid.md.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/neighbour_search.hpp"
#include "common/particle_store.hpp"
#include "common/phase_timer.hpp"
#include "common/physics.hpp"
#include "common/scene/scene_spec.hpp"
#include "fluid/mps_fluid.hpp"
#include "fluid/register_fluid.hpp"

using namespace mpsfsi;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_fluid_case SCENE [key.path=value ...]\n");
    return 2;
  }
  std::vector<std::string> overrides(argv + 2, argv + argc);
  const SceneSpec scene = load_scene(argv[1], overrides);
  ParticleStore ps;
  build_particles(scene, ps);
  const PhysicsSection* sec = nullptr;
  for (const auto& s : scene.physics)
    if (s.name == "fluid") sec = &s;
  if (sec == nullptr) { std::fprintf(stderr, "no fluid section\n"); return 2; }
  MpsFluid fluid(read_fluid_config(*sec, scene), scene);
  NeighbourSearch ns;
  PhaseTimers timers;
  RunContext ctx{scene, ps, ns, timers, {}, 0.0, 0};
  fluid.setup(ctx);
  const double l0 = scene.spacing, rho = fluid.density(), end = scene.time.end;
  const double print_every = std::getenv("PRINT_EVERY") ? std::atof(std::getenv("PRINT_EVERY")) : 0.1;
  double next_print = 0.0, iters = 0.0, ke_peak = 0.0;
  // Wall pressure: mean over the wall particles (not dummies) each step, and
  // its time average over the run (to compare PPE tolerances, docs/fluid.md).
  double wall_p_sum = 0.0;
  long wall_p_steps = 0;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    while (ctx.time < end - 1e-12) {
      const double dt = std::min(scene.time.dt, fluid.max_dt(ctx));  // never shortened, as in the driver
      fluid.step(ctx, dt);
      ctx.time += dt;
      ++ctx.step;
      iters += fluid.records().back().iterations;
      auto u = ps.field<Vec2>("velocity");
      auto k = ps.kind();
      double ke = 0.0, umax = 0.0;
      for (std::size_t i = 0; i < ps.size(); ++i)
        if (k[i] == Kind::fluid) {
          ke += 0.5 * rho * l0 * l0 * norm2(u[i]);
          umax = std::max(umax, norm(u[i]));
        }
      ke_peak = std::max(ke_peak, ke);
      double wp = 0.0;
      std::size_t nw = 0;
      auto pr = ps.field<double>("pressure");
      for (std::size_t i = 0; i < ps.size(); ++i)
        if (k[i] == Kind::wall) { wp += pr[i]; ++nw; }
      wp /= static_cast<double>(std::max<std::size_t>(nw, 1));
      wall_p_sum += wp;
      ++wall_p_steps;
      if (ctx.time >= next_print - 1e-12) {
        std::printf("t %.3f  KE %.4e J/m  |u|max %.4f m/s  it/step %.1f  surface %zu  collisions %zu  wall p %.6g Pa\n",
                    ctx.time, ke, umax, iters / static_cast<double>(ctx.step), fluid.records().back().surface,
                    fluid.records().back().collisions, wp);
        if (!fluid.front_history().empty()) std::printf("    front x %.5f m\n", fluid.front_history().back().second);
        next_print += print_every;
      }
    }
  } catch (const std::exception& e) {
    std::printf("FAILED at t = %.4f: %s\n", ctx.time, e.what());
  }
  {  // mean speed and surface fraction of the fluid by height (rows of l0)
    auto u = ps.field<Vec2>("velocity");
    auto pos = ps.position();
    auto surf = ps.field<std::uint8_t>("free_surface");
    auto k = ps.kind();
    std::vector<double> su(64, 0.0), ns(64, 0.0), cnt(64, 0.0);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (k[i] != Kind::fluid) continue;
      const long r = std::lround((pos[i].y - scene.domain_min.y) / l0) % 64;
      su[static_cast<std::size_t>(r)] += norm(u[i]);
      ns[static_cast<std::size_t>(r)] += surf[i];
      cnt[static_cast<std::size_t>(r)] += 1;
    }
    for (std::size_t r = 0; r < 64; ++r)
      if (cnt[r] > 0)
        std::printf("row y %.3f: %3.0f particles, mean |u| %.4f m/s, surface %3.0f\n",
                    scene.domain_min.y + l0 * static_cast<double>(r), cnt[r], su[r] / cnt[r], ns[r]);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<Check> checks;
  fluid.checks(ctx, checks);
  for (const auto& c : checks)
    std::printf("check %-34s measured %.5g ref %.5g err %.4g tol %.3g %s\n", c.name.c_str(), c.measured, c.reference,
                c.error, c.tolerance, c.pass ? "PASS" : "FAIL");
  std::printf("%zu particles, %d steps, %.2f s wall, %.1f PPE iterations/step, KE peak %.4e J/m\n", ps.size(),
              static_cast<int>(ctx.step), wall, iters / std::max(1.0, static_cast<double>(ctx.step)), ke_peak);
  std::printf("wall pressure, time average of the mean over wall particles: %.8g Pa\n",
              wall_p_sum / static_cast<double>(std::max(1L, wall_p_steps)));
  return 0;
}
