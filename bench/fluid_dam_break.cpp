// Benchmark of the MPS fluid step on a dam break (issue 4, "Speed").
//   bench_fluid_dam_break [particles_per_L=100] [steps=20] [solver=cg_ic] [tolerance=1e-8] [starts=warm,cold]
//                         [amg_setup_every=1000] [weight_cap=0.5] [amg_cycle=additive_fine] [KEY=VALUE ...]
// Builds the Koshizuka & Oka column (L x 2L, L = 0.1 m, l0 = L/particles_per_L)
// in a tank 5L wide, runs a few warm-up steps, then `steps` timed steps with
// warm start and the same number without, and prints particle-steps per second,
// time per phase, PPE iterations per step, and the process's maximum resident
// set size per particle (starts=warm skips the cold runs, for large N), and
// for amg_hypre the preconditioner setups in the timed steps with their cost.
// The particles are sorted by cell as a run sorts them (MPSFSI_BENCH_ORDER=
// built: the builder's order, bench/dam_break_scene.hpp).
// Any argument with '=' is a key of the scene's fluid section (docs/fluid.md,
// "Scene keys"), read as `--set physics.0.fluid.KEY=VALUE` would be, e.g.
//   bench_fluid_dam_break 100 20 amg_hypre 1e-8 warm,cold 1000 0.5 additive_fine
//       source=mixed gradient=gc_minimum hyperviscosity=4e-11
// (the mixed source with the options it needs, nu4 scaled by l0^4 from the
// hydrostatic scene's 4e-7 at 1 cm). The positional arguments set their keys
// after these.
// Threads: OMP_NUM_THREADS.
#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/allocator_tuning.hpp"
#include "common/blas_spin.hpp"
#include "common/neighbour_search.hpp"
#include "common/particle_store.hpp"
#include "common/phase_timer.hpp"
#include "common/physics.hpp"
#include "common/scene/scene_spec.hpp"
#include "bench/dam_break_scene.hpp"
#include "fluid/mps_fluid.hpp"
#include "fluid/register_fluid.hpp"

using namespace mpsfsi;

namespace {

struct Result {
  double seconds = 0.0, iterations = 0.0;
  int setups = 0;              // preconditioner setups in the timed steps (amg_hypre)
  double setup_seconds = 0.0;  // their wall time (inside ppe_solve)
  PhaseTimers timers;
};

Result run(const SceneSpec& scene, FluidConfig cfg, int warmup, int steps) {
  ParticleStore ps;
  bench::build_bench_particles(scene, ps);
  NeighbourSearch ns;
  PhaseTimers warm_timers;
  MpsFluid fluid(cfg, scene);
  RunContext ctx{scene, ps, ns, warm_timers, {}, 0.0, 0};
  fluid.setup(ctx);
  const double dt = scene.time.dt;
  for (int k = 0; k < warmup; ++k) { fluid.step(ctx, dt); ctx.time += dt; ++ctx.step; }
  Result r;
  RunContext timed{scene, ps, ns, r.timers, {}, ctx.time, ctx.step};
  const int setups0 = fluid.ppe_setups();
  const double setup_s0 = fluid.ppe_setup_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) { fluid.step(timed, dt); timed.time += dt; ++timed.step; }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.setups = fluid.ppe_setups() - setups0;
  r.setup_seconds = fluid.ppe_setup_seconds() - setup_s0;
  const auto& rec = fluid.records();
  for (std::size_t k = rec.size() - static_cast<std::size_t>(steps); k < rec.size(); ++k) r.iterations += rec[k].iterations;
  r.iterations /= steps;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  tune_allocator_for_large_arrays();  // as the mpsfsi binary does (common/allocator_tuning.hpp)
  shorten_blas_thread_spin();        // as the mpsfsi binary does (common/blas_spin.hpp)
  const int per_l = argc > 1 ? std::atoi(argv[1]) : 100;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 20;
  const std::string solver = argc > 3 ? argv[3] : "cg_ic";
  const double tolerance = argc > 4 ? std::atof(argv[4]) : 1e-8;
  const std::string starts = argc > 5 ? argv[5] : "warm,cold";
  const int amg_setup_every = argc > 6 ? std::atoi(argv[6]) : 1000;  // the scene's default
  const double weight_cap = argc > 7 ? std::atof(argv[7]) : FluidConfig{}.weight_cap;  // spacings; 0 = Eq. (6)
  const std::string cycle = argc > 8 ? argv[8] : "additive_fine";  // amg_hypre only (fluid/amg_cycle.hpp)
  const std::vector<std::string> cycles = amg_cycle_names();
  if (std::find(cycles.begin(), cycles.end(), cycle) == cycles.end()) {
    std::string names;
    for (const auto& c : cycles) names += (names.empty() ? "" : ", ") + c;
    std::fprintf(stderr, "bench_fluid_dam_break: amg_cycle '%s' is not one of: %s\n", cycle.c_str(), names.c_str());
    return 2;
  }
  std::vector<std::string> fluid_keys;
  for (int a = 9; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg.find('=') == std::string::npos) {
      std::fprintf(stderr, "bench_fluid_dam_break: argument %d '%s' is not KEY=VALUE (a key of the fluid section)\n", a,
                   arg.c_str());
      return 2;
    }
    fluid_keys.push_back("physics.0.fluid." + arg);
  }
  SceneSpec scene;
  FluidConfig cfg;
  try {
    scene = parse_scene(bench::dam_break_scene_text(per_l) + "physics:\n  - fluid: {}\n", "the benchmark scene",
                        fluid_keys);
    cfg = read_fluid_config(scene.physics.at(0), scene);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_fluid_dam_break: %s\n", e.what());
    return 2;
  }
  ParticleStore probe;
  build_particles(scene, probe);
  const double n = static_cast<double>(probe.size());
  cfg.solver = solver;
  cfg.tolerance = tolerance;
  cfg.max_iterations = 100000;
  cfg.amg_setup_every = amg_setup_every;
  cfg.weight_cap = weight_cap;
  cfg.amg_cycle = amg_cycle_from_name(cycle);
  std::printf("dam break: %zu particles (%zu fluid), l0 = %.4g m, dt = %.3g s, %d threads, solver %s, tol %.0e, "
              "weight_cap %g%s%s\n",
              probe.size(), probe.count(Kind::fluid), scene.spacing, scene.time.dt, omp_get_max_threads(),
              solver.c_str(), cfg.tolerance, cfg.weight_cap, solver == "amg_hypre" ? ", amg_cycle " : "",
              solver == "amg_hypre" ? cycle.c_str() : "");
  for (int a = 9; a < argc; ++a) std::printf("%s%s", a == 9 ? "fluid keys: " : ", ", argv[a]);
  if (argc > 9) std::printf("\n");
  double iterations[2] = {-1.0, -1.0};  // warm, cold
  for (bool warm : {true, false}) {
    if (starts.find(warm ? "warm" : "cold") == std::string::npos) continue;
    cfg.warm_start = warm;
    const Result r = run(scene, cfg, 5, steps);
    iterations[warm ? 0 : 1] = r.iterations;
    std::printf("%s start: %.3e particle-steps/s, %.2f ms/step, %.1f PPE iterations/step\n", warm ? "warm" : "cold",
                n * steps / r.seconds, 1e3 * r.seconds / steps, r.iterations);
    for (const auto& [name, s] : r.timers.entries())
      std::printf("    %-13s %8.2f ms/step  %5.1f%%\n", name.c_str(), 1e3 * s / steps, 100.0 * s / r.seconds);
    if (r.setups > 0 || solver == "amg_hypre") {
      // The setups apart: how often a kept hierarchy is rebuilt depends on
      // how far the particles move per step, so a short window may hold
      // none; the step without them and the cost of one let a reader
      // amortise them at the rate of a longer run.
      const double rest = r.seconds - r.setup_seconds;
      std::printf("    preconditioner setups in the window: %d (%.1f ms each, %.2f ms/step); the steps without "
                  "them: %.2f ms/step = %.3e particle-steps/s\n",
                  r.setups, r.setups > 0 ? 1e3 * r.setup_seconds / r.setups : 0.0, 1e3 * r.setup_seconds / steps,
                  1e3 * rest / steps, n * steps / rest);
    }
  }
  if (iterations[0] >= 0.0 && iterations[1] > 0.0)
    std::printf("the warm start cuts the PPE iterations by %.1f %% (%.2f against %.2f per step; the counts are "
                "deterministic, the times are not)\n",
                100.0 * (1.0 - iterations[0] / iterations[1]), iterations[0], iterations[1]);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("max RSS %.1f MiB = %.0f bytes/particle\n", static_cast<double>(ru.ru_maxrss) / 1024.0,
              static_cast<double>(ru.ru_maxrss) * 1024.0 / n);
  return 0;
}
