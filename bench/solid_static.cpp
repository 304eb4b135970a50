// Solid static benchmark (issue 3, "Speed"): the cantilever at 4257 particles (assembly +
// factorisation + solve < 0.2 s), a back-substitution for a new load (< 1/10 of the
// factorisation), and a static solid of 1e5 particles (< 20 s, < 4 GiB).
// Usage: bench_solid_static [--skip-large]. Prints one line per measurement.
#include <sys/resource.h>

#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <span>
#include <string>
#include <vector>

#include "common/allocator_tuning.hpp"
#include "common/blas_spin.hpp"
#include "solid/analytic.hpp"
#include "solid/ghost_surface.hpp"
#include "solid/loads.hpp"
#include "solid/solid_model.hpp"

using namespace mpsfsi;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double cpu() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double max_rss_gib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / (1024.0 * 1024.0);  // ru_maxrss in KiB
}

// A beam [0, L] x [-h/2, h/2] at spacing l0, clamped at x = 0, parabolic shear at x = L.
struct Case {
  std::unique_ptr<SolidModel> model;
  std::vector<std::size_t> edge;
  std::vector<Vec2> edge_f;
  double build_s = 0.0;
};

Case make_beam(double L, double h, double l0) {
  Case c;
  const double t0 = now();
  const int nx = static_cast<int>(std::lround(L / l0)) + 1, ny = static_cast<int>(std::lround(h / l0)) + 1;
  std::vector<Vec2> p;
  p.reserve(static_cast<std::size_t>(nx) * ny);
  for (int b = 0; b < ny; ++b)
    for (int a = 0; a < nx; ++a) p.push_back({a * l0, -0.5 * h + b * l0});
  std::vector<std::uint32_t> m(p.size());
  std::iota(m.begin(), m.end(), 0u);
  Bonds bonds = build_bonds(p, m, 3.0 * l0, l0, {});
  const std::size_t n = p.size();
  c.model = std::make_unique<SolidModel>(std::move(bonds), std::vector<Lame>(n, lame_constants(1e7, 0.3, Plane::stress)),
                                         std::vector<double>(n, 1.0), std::vector<ViscoPlastic>(n), Plane::stress,
                                         std::vector<double>(n, 0.3));
  const TimoshenkoBeam beam{1000.0, L, h, 1e7, 0.3, Plane::stress};
  std::vector<Vec2> xe;
  for (std::size_t k = 0; k < n; ++k) {
    if (p[k].x < 1e-9) {
      const Vec2 g = beam.displacement(0.0, p[k].y);
      c.model->fix(k, 0, g.x);
      c.model->fix(k, 1, g.y);
    }
    if (std::abs(p[k].x - L) < 1e-9) { c.edge.push_back(k); xe.push_back(p[k]); }
  }
  c.edge_f = edge_forces(xe, [&](const Vec2& x) { return Vec2{0.0, beam.tau_xy(x.y)}; }, l0, Vec2{0.0, 1000.0});
  c.build_s = now() - t0;
  return c;
}

// The factorisation again with the solid's choice of ordering (solid/fill_ordering.hpp)
// and with the solver's own, alternated, best of `reps` each: their ratio in one run. Also
// the sweep through the sparse solver itself, without the dense band (solid/band_factor.hpp),
// and for the LU the band with partial pivoting in place of the envelope's LU without
// (solid/envelope_lu.hpp), and the envelope's LU without its lookahead.
void compare_orderings(const SolidModel& m, LinearSolver solver, int reps) {
  const char* name = solver == LinearSolver::umfpack ? "UMFPACK" : "CHOLMOD";
  const int variants = solver == LinearSolver::umfpack ? 5 : 3;
  double best[5] = {1e300, 1e300, 1e300, 1e300, 1e300};
  std::string chosen, pivoted;
  for (int r = 0; r < reps; ++r)
    for (int v = 0; v < variants; ++v) {  // 0 the solid's, 1 the solver's own, 2 sweep without band, 3 band LU,
      SpringSolver s;                     // 4 the envelope LU without its lookahead
      s.allow_band(v != 2);
      s.allow_envelope(v != 3);
      s.allow_lookahead(v != 4);
      const double t0 = now();
      s.factorize(m.matrix(), m.fixed(), {}, solver, v == 1 ? std::span<const Vec2>{} : std::span<const Vec2>(m.bonds().x0));
      best[v] = std::min(best[v], now() - t0);
      if (v == 0) chosen = s.ordering();
      if (v == 3) pivoted = s.ordering();
    }
  std::printf("  factorisation again (best of %d): the solid's ordering (%s) %.4f s | the solver's own %.4f s | ratio %.2f\n",
              reps, chosen.c_str(), best[0], best[1], best[1] / best[0]);
  std::printf("  the sweep through %s (no band) %.4f s | ratio to the solid's %.2f\n", name, best[2], best[2] / best[0]);
  if (variants == 5 && pivoted != chosen)
    std::printf("  without the envelope (%s) %.4f s | ratio to the solid's %.2f\n", pivoted.c_str(), best[3], best[3] / best[0]);
  if (variants == 5 && chosen == "sweep, envelope LU")
    std::printf("  the envelope LU without its lookahead (panels in sequence, the BLAS's threads) %.4f s | ratio %.2f\n",
                best[4], best[4] / best[0]);
}

void run(const char* label, double L, double h, double l0) {
  Case c = make_beam(L, h, l0);
  for (std::size_t q = 0; q < c.edge.size(); ++q) c.model->add_point_force(c.edge[q], c.edge_f[q]);
  // CPU time of the assembly alone (an extra assembly, for the split of the CPU time).
  const double ca0 = cpu();
  { const SparseMatrixD A = assemble_spring_matrix(c.model->bonds(), std::vector<Lame>(c.model->size(), lame_constants(1e7, 0.3, Plane::stress)), {}); (void)A; }
  const double cpu_assembly = cpu() - ca0;
  const double t0 = now(), c0 = cpu();
  c.model->prepare_static(LinearSolver::cholmod);
  const double t1 = now(), c1 = cpu();
  c.model->solve_static();
  const double t2 = now(), c2 = cpu();
  // A new load: back-substitution only (average of 10).
  const int reps = 10;
  for (int r = 0; r < reps; ++r) {
    c.model->add_point_force(c.edge[0], Vec2{0.0, 1.0});
    c.model->solve_static();
  }
  const double t3 = now(), c3 = cpu();
  const double assembly = c.model->assembly_seconds(), factor = c.model->solver().factor_seconds();
  const double back = (t3 - t2) / reps;
  std::printf("%s: particles %zu, dofs %zu, nnz(A) %lld\n", label, c.model->size(), c.model->solver().free_dofs(),
              static_cast<long long>(c.model->matrix().nonZeros()));
  std::printf("  bonds build %.3f s | assembly %.4f s | factorisation %.4f s | first solve %.4f s\n", c.build_s,
              assembly, factor, t2 - t1);
  std::printf("  assembly + factorisation + solve = %.4f s (ordering: %s)\n", (t1 - t0) + (t2 - t1), c.model->solver().ordering());
  std::printf("  back-substitution (new load) %.5f s = %.3f of the factorisation\n", back, back / factor);
  std::printf("  CPU: assembly %.4f s | factorisation %.4f s | solve %.4f s | total %.4f s | back-substitution %.5f s\n",
              cpu_assembly, (c1 - c0) - cpu_assembly, c2 - c1, c2 - c0, (c3 - c2) / reps);
  std::printf("  CPU time of all the above %.4f s (wall %.4f s; the machine is shared)\n", c3 - c0, t3 - t0);
  std::printf("  max RSS so far %.3f GiB\n", max_rss_gib());
  // After the RSS line: the comparison holds a second factor besides the model's.
  compare_orderings(*c.model, LinearSolver::cholmod, c.model->size() > 20000 ? 1 : 3);
}

// The same beam with surface: ghost (solid/ghost_surface.hpp): the ghost-extended matrix
// (not symmetric) and its load, LU (UMFPACK, or the sweep's dense band).
void run_ghost(const char* label, double L, double h, double l0) {
  Case c = make_beam(L, h, l0);
  const TimoshenkoBeam beam{1000.0, L, h, 1e7, 0.3, Plane::stress};
  const double t0 = now(), c0 = cpu();
  GhostSurface gs(c.model->bonds(), c.model->lame());
  GhostSides sides;
  sides[static_cast<std::size_t>(GhostSide::left)].kind = GhostSideCondition::Kind::dirichlet;  // Eq. (31), fixed
  sides[static_cast<std::size_t>(GhostSide::right)].traction = [&](const Vec2& x) { return Vec2{0.0, beam.tau_xy(x.y)}; };
  GhostSurface::System sys = gs.assemble(sides);
  const std::size_t nnz = static_cast<std::size_t>(sys.A.nonZeros());
  c.model->set_matrix(std::move(sys.A));
  for (std::size_t d = 0; d < sys.load.size(); ++d) c.model->force()[d] += sys.load[d];
  const double ta = now();
  c.model->prepare_static(LinearSolver::umfpack);
  const double t1 = now();
  c.model->solve_static();
  const double t2 = now(), c2 = cpu();
  const double tip = c.model->displacement()[c.edge[c.edge.size() / 2]].y;
  const int reps = 10;
  for (int r = 0; r < reps; ++r) {
    c.model->add_point_force(c.edge[0], Vec2{0.0, 1.0});
    c.model->solve_static();
  }
  const double t3 = now();
  const double factor = c.model->solver().factor_seconds(), back = (t3 - t2) / reps;
  std::printf("%s: particles %zu, dofs %zu, nnz(A) %zu\n", label, c.model->size(), c.model->solver().free_dofs(), nnz);
  std::printf("  ghost assembly (matrix + load) %.4f s | factorisation (LU) %.4f s | first solve %.4f s\n",
              ta - t0, factor, t2 - t1);
  std::printf("  assembly + factorisation + solve = %.4f s (CPU %.4f s; ordering: %s)\n", t2 - t0, c2 - c0, c.model->solver().ordering());
  std::printf("  back-substitution (new load) %.5f s = %.3f of the factorisation\n", back, back / factor);
  std::printf("  tip deflection error %.4f %% (Timoshenko)\n", 100.0 * (tip / beam.tip_deflection() - 1.0));
  compare_orderings(*c.model, LinearSolver::umfpack, 3);
}

}  // namespace

int main(int argc, char** argv) {
  tune_allocator_for_large_arrays();  // as the mpsfsi binary does (common/allocator_tuning.hpp)
  shorten_blas_thread_spin();        // as the mpsfsi binary does (common/blas_spin.hpp)
  // --skip-large: the two cantilevers only; --ghost-first: the ghost cantilever first, in
  // a fresh process (its memory not yet touched by the literal run before it).
  bool skip_large = false, ghost_first = false;
  for (int a = 1; a < argc; ++a) {
    if (std::strcmp(argv[a], "--skip-large") == 0) skip_large = true;
    else if (std::strcmp(argv[a], "--ghost-first") == 0) ghost_first = true;
    else {
      std::fprintf(stderr, "usage: bench_solid_static [--skip-large] [--ghost-first]\n");
      return 2;
    }
  }
  if (ghost_first) run_ghost("cantilever 4257, surface: ghost", 4.0, 1.0, 1.0 / 32.0);
  run("cantilever 4257", 4.0, 1.0, 1.0 / 32.0);
  if (!ghost_first) run_ghost("cantilever 4257, surface: ghost", 4.0, 1.0, 1.0 / 32.0);
  if (!skip_large) run("static solid 1e5 (beam 40 x 2.5, spacing 1/32)", 40.0, 2.5, 1.0 / 32.0);
  return 0;
}
