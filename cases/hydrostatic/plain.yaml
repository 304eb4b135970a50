# Hydrostatic tank: a water column at rest in a tank (issue 4, docs/fluid.md).
# Check: after settling, the time-averaged pressure of the left wall's inner
# layer within 2% of rho g (y_s - y) (RMS over the depth, relative to rho g H)
# and the bottom layer's pressure within 2% of rho g (y_s - y_b); y_s is the
# mean height of the free-surface particles. Coarse (l0 = 1 cm, ~700 particles)
# so that the regression test runs in seconds.
# This is the tank with the paper's defaults (Eq. 11 with the minimum, p = 0 at
# the surface particles): the wall pressure passes (1.1% / 1.0%) but the
# kinetic energy does not decay; cases/hydrostatic/scene.yaml passes both.
name: hydrostatic_plain
description: water column at rest in a tank; wall pressure against rho g h
spacing: 0.01            # m
domain: {min: [-0.1, -0.1], max: [0.35, 0.5]}
body_force: [0, -9.81]   # m/s^2
time: {end: 1.5, dt: 0.002}
output: {every: 0.1}
materials:
  water: {type: fluid, density: 1000, viscosity: 1.0e-6}
regions:
  - {name: water, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [0.2, 0.2]}
  - {name: tank, kind: wall, shape: wall, min: [0, 0], max: [0.2, 0.3], sides: [left, right, bottom],
     layers: 2, dummy_layers: 2}
physics:
  - fluid:
      solver: cg_ic
      tolerance: 1.0e-8
      source: classic
      relaxation: 0.2      # see docs/fluid.md: relaxation 1.0, or dt = 0.001 s, diverge here
      checks:
        hydrostatic:
          wall_region: tank
          x_min: -0.015        # the left wall's inner layer, x = -l0
          x_max: -0.005
          y_min: -0.005        # from the floor up (the corner below belongs to the bottom)
          bottom_y_min: -0.015 # the bottom wall's inner layer, y = -l0
          bottom_y_max: -0.005
          bottom_x_min: 0.0
          bottom_x_max: 0.2
          average_from: 0.5    # s: pressure averaged over [0.5, 1.5] s
          tolerance: 0.02
          # Issue 4: the kinetic energy decays after settling. The mean over the
          # last 0.3 s must be below a tenth of the peak of the first 0.3 s (the
          # settling of the initial lattice); fails here: the paper's defaults do not decay.
          kinetic_energy: {peak_until: 0.3, late_from: 1.2, max_ratio: 0.1}
