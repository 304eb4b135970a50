// The dam-break scene of the fluid benchmarks (Koshizuka & Oka 1996 column, L = 0.1 m,
// per_l particles per L, dt = 0.1 l0 / (1 m/s)), as YAML text.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "common/driver.hpp"
#include "common/particle_store.hpp"
#include "common/scene/scene_spec.hpp"

namespace mpsfsi::bench {

inline std::string dam_break_scene_text(int per_l) {
  const double L = 0.1, l0 = L / per_l;
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "name: bench\nspacing: %.10g\ndomain: {min: [-0.05, -0.05], max: [0.55, 0.35]}\n"
                "body_force: [0, -9.81]\ntime: {end: 1, dt: %.10g}\n"
                "materials: {water: {type: fluid, density: 1000, viscosity: 1.0e-6}}\n"
                "regions:\n"
                "  - {name: water, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [%.10g, %.10g]}\n"
                "  - {name: tank, kind: wall, shape: wall, min: [0, 0], max: [0.5, 0.3], sides: [left, right, bottom],"
                " layers: 2, dummy_layers: 2}\n",
                l0, 0.1 * l0 / 1.0, L - l0, 2 * L - l0);
  return buf;
}

// The particles of a benchmark scene, in the order a run has them: sorted by
// cell (build_sorted_particles, as run_scene does). MPSFSI_BENCH_ORDER=built
// keeps the builder's order instead (regions one after the other: the walls'
// rows then sit far from the fluid rows next to them), to show what the
// order costs.
inline void build_bench_particles(const SceneSpec& scene, ParticleStore& store) {
  const char* order = std::getenv("MPSFSI_BENCH_ORDER");
  if (order != nullptr && std::strcmp(order, "built") == 0) {
    build_particles(scene, store);
  } else {
    build_sorted_particles(scene, store);
  }
}

}  // namespace mpsfsi::bench
