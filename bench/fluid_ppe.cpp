// Benchmark of the PPE solvers alone on one dam-break pressure system
// (issue 4, "Speed"; docs/fluid-speed.md).
//   bench_fluid_ppe [particles_per_L=100] [tolerance=1e-8] [repeats=3] [warmup_steps=5] [solvers=all]
//                   [tolerances=1e-4,1e-5,1e-6,1e-7,1e-8]
// Runs the dam break of bench_fluid_dam_break for warmup_steps (with the
// first solver of the list), assembles the PPE of the state reached (as MpsFluid::step does:
// number density, free surface, classic source, Laplacian matrix), then
// solves it with each solver `repeats` times from zero (cold) and from the
// last pressure field (warm), and prints ms per solve, iterations and the
// residual. "cg_ic_float" is cg_ic with the factor applied in single precision.
// solvers: comma-separated names. Threads: OMP_NUM_THREADS.
// Then the effect of the tolerance on the wall pressure of this one solve:
// cg_ic at each of `tolerances` (warm start) against cg_ic at 1e-12: the
// change of the mean pressure over the wall particles and the largest change
// at a wall particle, relative to that mean.
#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "common/kernel.hpp"
#include "common/neighbour_search.hpp"
#include "common/operators.hpp"
#include "common/particle_store.hpp"
#include "common/phase_timer.hpp"
#include "common/physics.hpp"
#include "common/scene/scene_spec.hpp"
#include "fluid/csr_row.hpp"
#include "fluid/ic_cg.hpp"
#include "bench/dam_break_scene.hpp"
#include "fluid/mps_fluid.hpp"
#include "fluid/mps_kernels.hpp"
#include "fluid/ppe_solver.hpp"

using namespace mpsfsi;

namespace {

// cg_ic with the factor in float (Ic0Factor::set_single_precision(true)).
class CgIcFloat final : public PpeSolver {
 public:
  CgIcFloat(double tol, int max_it) : tol_(tol), max_it_(max_it) { f_.set_single_precision(true); }
  std::string name() const override { return "cg_ic_float"; }
  PpeSolveInfo solve(const PpeSystem& sys, std::vector<double>& x) override {
    if (!f_.compute(sys)) return {};
    return ic0_cg_solve(sys, f_, x, tol_, max_it_);
  }

 private:
  double tol_;
  int max_it_;
  Ic0Factor f_;
};

}  // namespace

int main(int argc, char** argv) {
  const int per_l = argc > 1 ? std::atoi(argv[1]) : 100;
  const double tol = argc > 2 ? std::atof(argv[2]) : 1e-8;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 3;
  const int warmup = argc > 4 ? std::atoi(argv[4]) : 5;
  std::vector<std::string> solvers;
  if (argc > 5) {
    std::stringstream ss(argv[5]);
    for (std::string s; std::getline(ss, s, ',');) solvers.push_back(s);
  } else {
    solvers = ppe_solver_names();
    solvers.emplace_back("cg_ic_float");
  }
  const SceneSpec scene = parse_scene(bench::dam_break_scene_text(per_l), "bench_fluid_ppe");
  ParticleStore ps;
  bench::build_bench_particles(scene, ps);
  FluidConfig cfg;
  cfg.solver = solvers.front() == "cg_ic_float" ? "cg_ic" : solvers.front();
  MpsFluid fluid(cfg, scene);
  NeighbourSearch ns;
  PhaseTimers timers;
  RunContext ctx{scene, ps, ns, timers, {}, 0.0, 0};
  fluid.setup(ctx);
  const double dt = scene.time.dt;
  for (int k = 0; k < warmup; ++k) { fluid.step(ctx, dt); ctx.time += dt; ++ctx.step; }
  // The PPE of the state reached, assembled as MpsFluid::step does.
  const std::size_t n = ps.size();
  std::vector<Role> role(n);
  roles_from_kinds(ps.kind(), role);
  const int h_n = ns.add_radius(cfg.re_n * scene.spacing), h_lap = ns.add_radius(cfg.re_lap * scene.spacing);
  ns.rebuild(ps.position());
  const NeighbourList& nd = ns.list(h_n);
  const NeighbourList& lap = ns.list(h_lap);
  std::vector<double> number(n), source(n);
  std::vector<std::uint8_t> surface(n);
  number_density(nd, number);
  detect_free_surface(nd, role, number, cfg.beta, fluid.n0_density(),
                      cfg.surface_count_ratio * square_lattice_constants(scene.spacing, cfg.re_n * scene.spacing).neighbours,
                      surface);
  classic_source(number, fluid.n0_density(), fluid.density(), dt, cfg.relaxation, source);
  PpeSystem sys;
  std::vector<std::int32_t> unknown;
  assemble_ppe(lap, role, surface, source, fluid.n0_laplacian(), fluid.lambda0(), sys, unknown,
               fluid.density() * cfg.compressibility / (dt * dt));
  std::vector<double> warm(sys.rows(), 0.0);
  auto p = ps.field<double>("pressure");
  for (std::size_t i = 0; i < n; ++i)
    if (unknown[i] >= 0) warm[static_cast<std::size_t>(unknown[i])] = p[i];
  double rr = 0.0, bb = 0.0;  // relative residual of the warm guess (cold: 1)
  for (std::size_t i = 0; i < sys.rows(); ++i) {
    double r = sys.rhs[i];
    for (auto k = sys.row_start[i]; k < sys.row_start[i + 1]; ++k)
      r -= sys.value[static_cast<std::size_t>(k)] * warm[static_cast<std::size_t>(sys.column[static_cast<std::size_t>(k)])];
    rr += r * r;
    bb += sys.rhs[i] * sys.rhs[i];
  }
  std::printf("dam break PPE after %d steps: %zu particles, %zu unknowns, %zu nonzeros (%.1f per row), %d threads, "
              "tol %.0e\n",
              warmup, n, sys.rows(), sys.value.size(),
              static_cast<double>(sys.value.size()) / static_cast<double>(sys.rows()), omp_get_max_threads(), tol);
  std::printf("warm guess (last step's pressure): relative residual %.3e\n", std::sqrt(rr / bb));
  {
    // The floor of any Krylov PPE solve: one CSR matrix-vector product, OpenMP
    // over rows. A PCG iteration costs at least one, plus its preconditioner's
    // sweeps. Two row loops, interleaved (this VM drifts): one running sum,
    // and the four partial sums of csr_row_dot that pcg.cpp and the cycle use.
    std::vector<double> y(sys.rows()), xv(warm);
    const auto rows = static_cast<std::ptrdiff_t>(sys.rows());
    std::vector<double> one_sum, four_sums;
    for (int r = 0; r < 100; ++r) {
      for (int four = 0; four < 2; ++four) {
        const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < rows; ++i) {
          const auto lo = static_cast<std::size_t>(sys.row_start[static_cast<std::size_t>(i)]);
          const auto hi = static_cast<std::size_t>(sys.row_start[static_cast<std::size_t>(i) + 1]);
          double acc = 0.0;
          if (four) {
            acc = csr_row_dot(lo, hi, sys.column.data(), sys.value.data(), xv.data());
          } else {
            for (std::size_t k = lo; k < hi; ++k) acc += sys.value[k] * xv[static_cast<std::size_t>(sys.column[k])];
          }
          y[static_cast<std::size_t>(i)] = acc;
        }
        (four ? four_sums : one_sum).push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        xv[0] += 1e-300 * y[0];  // keep the product live
      }
    }
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v[v.size() / 2];
    };
    std::printf("matrix-vector product (100 each, interleaved, %d threads): one running sum %.3f ms median, "
                "%.3f best; four partial sums (csr_row_dot) %.3f median, %.3f best\n",
                omp_get_max_threads(), 1e3 * median(one_sum), 1e3 * *std::min_element(one_sum.begin(), one_sum.end()),
                1e3 * median(four_sums), 1e3 * *std::min_element(four_sums.begin(), four_sums.end()));
  }
  for (const auto& name : solvers) {
    std::unique_ptr<PpeSolver> s;
    if (name == "cg_ic_float") s = std::make_unique<CgIcFloat>(tol, 100000);
    else s = make_ppe_solver(name, tol, 100000, PpeFailure::report);
    for (bool is_warm : {false, true}) {
      double best = 1e300;
      PpeSolveInfo info;
      for (int r = 0; r < repeats; ++r) {
        std::vector<double> x = is_warm ? warm : std::vector<double>(sys.rows(), 0.0);
        const auto t0 = std::chrono::steady_clock::now();
        info = s->solve(sys, x);
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }
      std::printf("  %-13s %s: %9.2f ms (best of %d), %5d iterations, residual %.2e%s\n", name.c_str(),
                  is_warm ? "warm" : "cold", 1e3 * best, repeats, info.iterations, info.residual,
                  info.converged ? "" : "  NOT CONVERGED");
    }
  }
  {
    std::vector<double> tols{1e-4, 1e-5, 1e-6, 1e-7, 1e-8};
    if (argc > 6) {
      tols.clear();
      std::stringstream ss(argv[6]);
      for (std::string t; std::getline(ss, t, ',');) tols.push_back(std::atof(t.c_str()));
    }
    auto kind = ps.kind();
    auto wall_pressures = [&](const std::vector<double>& x) {
      std::vector<double> w;
      for (std::size_t i = 0; i < n; ++i)
        if (kind[i] == Kind::wall) w.push_back(unknown[i] >= 0 ? x[static_cast<std::size_t>(unknown[i])] : 0.0);
      return w;
    };
    std::vector<double> ref = warm;
    make_ppe_solver("cg_ic", 1e-12, 100000, PpeFailure::report)->solve(sys, ref);
    const std::vector<double> wref = wall_pressures(ref);
    double mref = 0.0;
    for (double v : wref) mref += v;
    mref /= static_cast<double>(wref.size());
    std::printf("wall pressure (%zu wall particles), reference cg_ic at 1e-12: mean %.6g Pa\n", wref.size(), mref);
    for (double t : tols) {
      std::vector<double> x = warm;
      const auto info = make_ppe_solver("cg_ic", t, 100000, PpeFailure::report)->solve(sys, x);
      const std::vector<double> w = wall_pressures(x);
      double m = 0.0, dmax = 0.0;
      for (std::size_t k = 0; k < w.size(); ++k) {
        m += w[k];
        dmax = std::max(dmax, std::abs(w[k] - wref[k]));
      }
      m /= static_cast<double>(w.size());
      std::printf("  tol %.0e: %4d iterations, mean wall p changes by %.2e (relative), largest change %.2e of the mean\n",
                  t, info.iterations, std::abs(m - mref) / std::abs(mref), dmax / std::abs(mref));
    }
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("max RSS %.1f MiB = %.0f bytes/particle\n", static_cast<double>(ru.ru_maxrss) / 1024.0,
              static_cast<double>(ru.ru_maxrss) * 1024.0 / static_cast<double>(n));
  return 0;
}
