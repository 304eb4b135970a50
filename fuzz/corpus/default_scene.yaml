# The default scene: a small tank of water particles at rest. With no physics
# declared, nothing moves; the run still builds the particles and writes every
# output (VTK frames, .pvd, probes, summary.json). Once the fluid module and the
# coupling land, the default scene becomes the water drop on the cantilever.
name: default
description: particles at rest in a tank (no physics declared)
spacing: 0.01            # m
domain: {min: [-0.1, -0.1], max: [0.6, 0.5]}
time: {end: 0.1, dt: 0.001}
output: {every: 0.05}
materials:
  water: {type: fluid, density: 1000, viscosity: 1.0e-6}
regions:
  - {name: water, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [0.2, 0.2]}
  - {name: tank, kind: wall, shape: wall, min: [0, 0], max: [0.5, 0.4], sides: [left, right, bottom],
     layers: 2, dummy_layers: 2}
probes:
  - {name: centre_x, type: point, field: position, at: [0.1, 0.1]}
  - {name: water_count, type: body, field: kind, region: water}
checks:
  - {name: centre_position_x, probe: centre_x, component: 0, reference: 0.1, tolerance: 1.0e-12,
     relative: false}
