# Dynamic check (issue 3): a cantilever L = 8, h = 1 (clamped, u = 0 at x = 0), released at
# t = 0 from the static deflection under a tip load (initial: static; the load has until: 0),
# oscillates freely. Checks: first bending frequency against Euler-Bernoulli clamped-free,
# f = 1.8751^2/(2 pi) sqrt(EI/(rho A L^4)) = 7.98 Hz, within 3 %; total energy (kinetic +
# elastic) does not grow over 20 periods (2.5 s). Implicit Newmark (average acceleration,
# unconditionally stable) on the prefactorised matrix, dt = T/100.
# Spacing 1/8 (65 x 9 = 585 particles) with surface: trapezoid (docs/solid.md): the edge
# rows get half a cell of mass and stiffness; measured 8.17-8.18 Hz (+2.4 %; literal model
# at 165 particles: 9.21 Hz, +15 %).
name: cantilever_dynamic_newmark
description: free vibration of a cantilever released from a static deflection (Newmark)
spacing: 0.125
domain: {min: [-1, -3], max: [9, 3]}
time: {end: 2.5, dt: 0.00125}
output: {every: 0.25}
materials:
  beam: {type: elastic, density: 1.0, young: 1.0e7, poisson: 0.3}
regions:
  - {name: beam, kind: solid, material: beam, shape: rectangle, min: [0, -0.5], max: [8, 0.5]}
physics:
  - solid:
      surface: trapezoid
      scheme: newmark
      initial: static
      boundaries:
        - {type: fixed, box: {min: [0, -0.5], max: [0, 0.5]}}
        - {type: point_load, at: [8, 0], force: [0, 100], until: 0}
      checks:
        frequency: {L: 8, h: 1, at: [8, 0], tolerance: 0.03, energy_tolerance: 0.01}
