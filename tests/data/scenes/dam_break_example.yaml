# A complete example scene: every top-level key, one of each region shape,
# probe type and a check. Used by tests/common/scene_*_test.cpp and shown in
# docs/scene-format.md (keep the two identical).
name: dam_break_example
description: water column in a tank with an elastic disk
spacing: 0.01                 # l0, m
lattice_origin: [0, 0]        # m
domain:
  min: [-0.1, -0.1]           # m
  max: [0.7, 0.5]
body_force: [0, -9.81]        # m/s^2
time:
  end: 0.5                    # s
  dt: 0.0005                  # s
output:
  every: 0.01                 # s
  fields: [pressure, velocity]
materials:
  water:
    type: fluid
    density: 1000             # kg/m^3
    viscosity: 1.0e-6         # m^2/s
  rubber:
    type: elastic
    density: 1100
    young: 1.0e6              # Pa
    poisson: 0.3
  clay:
    type: viscoplastic
    young: 2.0e6
    poisson: 0.2
    yield_stress: 1000        # Pa
    fluidity: 1.0e-3          # 1/(Pa s)
regions:
  - name: column
    kind: fluid
    material: water
    shape: rectangle
    min: [0, 0]
    max: [0.2, 0.4]
  - name: tank
    shape: wall
    min: [0, 0]
    max: [0.6, 0.45]
    sides: [left, right, bottom]
  - name: ball
    kind: solid
    material: rubber
    shape: disk
    center: [0.45, 0.1]
    radius: 0.05
  - name: wedge
    kind: solid
    material: clay
    shape: polygon
    points: [[0.3, 0.3], [0.4, 0.3], [0.35, 0.38]]
probes:
  - {name: p_wall, type: point, field: pressure, at: [0.6, 0.01]}
  - {name: front, type: line, field: velocity, from: [0, 0.005], to: [0.6, 0.005], samples: 61}
  - {name: tip, type: particle, field: position, particle: 0}
  - {name: ball_force, type: body, field: force, region: ball, every: 0.001}
checks:
  - {name: ball_drop, probe: tip, component: 1, reference: 0.0, tolerance: 0.01, relative: false}
physics:
  - fluid:
      solver: cg_ic
  - solid
  - coupling:
