# The default scene (`scripts/setup.sh run`): the water column of cases/dam_break
# (L = 0.1 m wide, 2L high, l0 = L/20) run on past that case's end, through the
# impact on the far wall, the run-up, the plunging return and the second impact,
# to t = 1 s. The tank's walls are 0.6 m high, so no water leaves it. Open
# runs/default/default.pvd in ParaView and colour by pressure or velocity;
# probes/p_far_wall.csv is the pressure at the foot of the far wall.
# tests/fluid/dam_break_test.cpp (DefaultScene.*) runs this file: it must reach
# t = 1 s with an energy that only falls (docs/fluid.md, "Robustness through
# impacts"). Once the fluid-structure coupling lands, the default scene becomes
# the paper's water drop on the cantilever.
name: default
description: a water column collapses, strikes the far wall and sloshes (MPS fluid)
spacing: 0.005           # m, L/20
domain: {min: [-0.05, -0.05], max: [0.55, 1.0]}
body_force: [0, -9.81]   # m/s^2
time: {end: 1.0, dt: 0.001}   # the adaptive dt below caps the Courant number
output: {every: 0.02}
materials:
  water: {type: fluid, density: 1000, viscosity: 1.0e-6}
regions:
  - {name: water, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [0.095, 0.195]}
  - {name: tank, kind: wall, shape: wall, min: [0, 0], max: [0.5, 0.6], sides: [left, right, bottom],
     layers: 2, dummy_layers: 2}
probes:
  - {name: p_far_wall, type: point, field: pressure, at: [0.5, 0.01]}
physics:
  - fluid:
      solver: cg_ic
      tolerance: 1.0e-8
      source: classic
      relaxation: 0.2
      dt: {mode: adaptive, courant: 0.2}
