// Fluid settings that are known to blow up, named after a blow-up
// (Physics::blowup_hint). The health checks that stop a run see a particle
// that is too fast or outside the domain; they cannot see that the scene chose
// a combination every measured run of which ended that way. Each hint names
// the keys, what was measured and the fix; docs/fluid.md has the runs.
#pragma once

#include <string>

#include "fluid/fluid_config.hpp"

namespace mpsfsi {

// The hints that apply to cfg, joined by "; ", or empty:
//  - a divergence source (`mixed`, `hs`) with the paper's plain correction
//    (gradient `minimum`, hyperviscosity 0): the hydrostatic tank and the dam
//    break at L/20 and L/40 blew up with mixed_gamma 0.01, 0.05 and 0.1, and
//    the tank with `hs` (hs_gamma 0; with 0.01 it broke the time-step limit in
//    46 steps; its dam break at L/20 ran, 27 % off the refdata front); with
//    gc_minimum or with hyperviscosity the mixed tank runs to its end
//    ("Divergence sources");
//  - the classic source with relaxation above 0.79: the linear analysis of the
//    position correction on the lattice puts the limit of the 8-spacing wave
//    there at re_lap 4.0 (c = 1.26 relaxation > 1), and relaxation 1.0 blew up
//    the dam break (t = 0.048 s) and both hydrostatic scenes (0.19, 0.24 s).
std::string known_unstable_settings(const FluidConfig& cfg);

// The settings beyond a stability limit of this lattice (l0, m) and largest step (dt_max,
// s), joined by "; ", or empty: a hyperviscosity above its explicit limit (dt nu4 L_max^2
// < 2, L_max ~ 2.4/l0^2), a moving wall faster than the Courant limit (|A| (omega +
// 1/ramp) dt / l0), a re_n that reaches fewer than 8 lattice neighbours
// (lattice_neighbours, of re_n).
std::string settings_beyond_limits(const FluidConfig& cfg, double l0, double dt_max, int lattice_neighbours);

}  // namespace mpsfsi
