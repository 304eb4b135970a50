# Wall crossing (issue 5): a 5 x 5 water block falls at 20 m/s onto a floor of
# one wall and one dummy row, with dt = 5 ms: 10 particle spacings per step, so
# in its third step (bottom row y = 0.25 -> 0.15 -> 0.05 -> below the floor)
# it passes through the floor. `mpsfsi run --max-courant 0` (the runaway check
# would stop it a step earlier) must stop with exit 3 and a message naming the
# wall (tests/app/reliability_cli_test.cpp).
name: thin_floor
spacing: 0.01            # m
domain: {min: [-0.5, -0.5], max: [0.5, 0.5]}
body_force: [0, -9.81]   # m/s^2
time: {end: 0.05, dt: 0.005}
output: {every: 0.05}     # frames at t = 0 and at the failure
materials:
  water: {type: fluid, density: 1000, viscosity: 1.0e-6}
regions:
  - {name: drop, kind: fluid, material: water, shape: rectangle, min: [0.05, 0.25], max: [0.09, 0.29],
     velocity: [0, -20]}
  - {name: floor, kind: wall, shape: wall, min: [0, 0], max: [0.2, 0.3], sides: [left, right, bottom],
     layers: 1, dummy_layers: 1}
physics:
  - fluid: {solver: cg_ic, source: classic, relaxation: 0.2}
