// Rebuild cost of the neighbour search (cell grid + CSR list) per particle at
// 1e4, 1e5 and 1e6 particles, re = 2.1 l0 (the fluid's number-density radius)
// and re = 4.0 l0 (its Laplacian radius, with the 2.1 l0 list filtered from it).
// Particles: a square lattice with +-0.1 l0 jitter, sorted by cell once (as the
// driver does). Run: build/bench/bench_neighbour_search [--benchmark_filter=...]
// Counter ns_per_particle: wall time of one rebuild divided by N.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <random>

#include "common/neighbour_search.hpp"
#include "common/particle_store.hpp"

namespace {

using mpsfsi::Vec2;

mpsfsi::ParticleStore jittered_lattice(std::size_t n, double l0) {
  const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  mpsfsi::ParticleStore s(n);
  auto p = s.position();
  std::mt19937_64 g(42);
  std::uniform_real_distribution<double> u(-0.1 * l0, 0.1 * l0);
  for (std::size_t i = 0; i < n; ++i)
    p[i] = {static_cast<double>(i % side) * l0 + u(g), static_cast<double>(i / side) * l0 + u(g)};
  mpsfsi::CellGrid grid;
  grid.build(p, 2.1 * l0);
  s.permute(grid.cell_order());
  return s;
}

void run(benchmark::State& state, std::initializer_list<double> radii) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const double l0 = 0.01;
  auto store = jittered_lattice(n, l0);
  mpsfsi::NeighbourSearch ns;
  for (double r : radii) ns.add_radius(r * l0);
  ns.rebuild(store.position());  // warm-up: allocation and first touch are not rebuild cost
  for (auto _ : state) {
    ns.rebuild(store.position());
    benchmark::DoNotOptimize(ns.list(0).index.data());
  }
  state.counters["particles"] = static_cast<double>(n);
  state.counters["threads"] = omp_get_max_threads();
  state.counters["ns_per_particle"] = benchmark::Counter(
      static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["pairs_per_particle"] = static_cast<double>(ns.list(0).pairs()) / static_cast<double>(n);
  state.counters["MiB"] = static_cast<double>(ns.bytes()) / (1024.0 * 1024.0);
}

void BM_Rebuild_re2_1(benchmark::State& s) { run(s, {2.1}); }
void BM_Rebuild_re4_0_and_2_1(benchmark::State& s) { run(s, {4.0, 2.1}); }

BENCHMARK(BM_Rebuild_re2_1)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Rebuild_re4_0_and_2_1)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
