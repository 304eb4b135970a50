// The dam-break scene of the fluid benchmarks (Koshizuka & Oka 1996 column, L = 0.1 m,
// per_l particles per L, dt = 0.1 l0 / (1 m/s)), as YAML text.
#pragma once

#include <cstdio>
#include <string>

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

}  // namespace mpsfsi::bench
