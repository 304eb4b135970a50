# Cantilever beam (paper §4.2, Fig. 5-7; issue 3). L = 4, h = 1, unit thickness,
# E = 1e7, nu = 0.3 (the paper's kg cm^-1 s^-2 units; the code never converts),
# plane stress, re = 3.0 l0. Support: Eq. (31) prescribed on the column x = 0 (the
# Timoshenko field there, P in +y). Load: parabolic shear traction at x = 4 with
# resultant P = 1000. Check: tip deflection v(4, 0) against Timoshenko (refdata
# README: v E / P = 271.60), sigma_x and tau_xy on x = 2 against theory.
# spacing 0.125 gives 33 x 9 = 297 particles, the coarsest lattice on which the stress
# checks have points >= 2 spacings from the free edges (at the paper's 85 particles,
# spacing 0.25, only y = 0 is, so those two checks cannot be evaluated there and fail;
# the tip check holds there too). The ladder (scripts/solid_convergence.sh) sets the
# spacing from 1/4 (85 particles) to 1/32 (4257).
# Surface treatment (docs/solid.md): particles sit on the lattice nodes including the
# surfaces, as the paper's counts imply. `surface: ghost` gives every particle its full
# lattice neighbourhood: ghost particles beyond the free sides continue the displacement
# with the traction-free condition, beyond the loaded end with the parabolic shear, and
# beyond the support (a Dirichlet side: Eq. 31 on the column x = 0) by the cubic through
# the support and three columns behind it (solid/ghost_surface.hpp; not in the paper,
# whose own boundary rule it replaces). The end load is then data of the ghosts, so
# `resultant` and `distribution` apply only to the other surface models. The ghosts and
# the interior stencil are exact for cubic fields, and the Timoshenko field is one: the
# tip error is rounding (1e-12 at 85 particles, 1.3e-10 at 4257). Other models, tip
# error at 85 / 175 / 297 / 1105 / 4257 particles: 23.5 / 12.4 / 7.3 / 1.7 / 0.27 %
# (`surface: trapezoid` with `distribution: consistent`), 41.8 / 29.8 / 22.9 / 11.5 /
# 5.7 % (the paper's literal model: `surface: literal`, `distribution: edge`, the defaults).
name: cantilever
description: end-loaded cantilever against Timoshenko (paper Fig. 5-7)
spacing: 0.125
domain: {min: [-1, -2], max: [5, 2]}
time: {end: 1.0, dt: 1.0}
materials:
  beam: {type: elastic, density: 1.0, young: 1.0e7, poisson: 0.3}
regions:
  - {name: beam, kind: solid, material: beam, shape: rectangle, min: [0, -0.5], max: [4, 0.5]}
physics:
  - solid:
      scheme: static
      re: 3.0
      plane: stress
      surface: ghost
      boundaries:
        - {type: prescribed, function: timoshenko, P: 1000, L: 4, h: 1, box: {min: [0, -0.5], max: [0, 0.5]}}
        - {type: traction, box: {min: [4, -0.5], max: [4, 0.5]}, value: [0, 1500], profile: parabolic,
           resultant: [0, 1000]}
      checks:
        timoshenko: {P: 1000, L: 4, h: 1, tolerance: 0.01, stress_tolerance: 0.05, stress_x: 2.0, edge_margin: 2}
