# Wave tank: a piston wave maker (Eq. 36) at the left end of a flat-bed tank
# of still-water depth h = 0.15 m. Check: the crest-to-trough wave height at a
# gauge 1.0 m from the piston, in a window after the ramp and before the
# reflection from the far wall returns, within 10% of linear piston
# wave-maker theory H = S 2 (cosh 2kh - 1)/(sinh 2kh + 2kh), S = 2 A0 (refdata).
name: wave_tank
description: piston wave maker, flat bed, depth 0.15 m, T = 1 s, A0 = 0.01 m
spacing: 0.01            # m
domain: {min: [-0.1, -0.1], max: [2.6, 0.5]}
body_force: [0, -9.81]   # m/s^2
time: {end: 4.0, dt: 0.002}
output: {every: 0.1}
materials:
  water: {type: fluid, density: 1000, viscosity: 1.0e-6}
regions:
  # 15 rows of particles y = 0 .. 0.14 m: water from the bed surface y = -l0/2
  # to y = 0.145 m, depth 0.15 m.
  - {name: water, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [2.49, 0.14]}
  - {name: piston, kind: wall, shape: wall, min: [0, 0], max: [2.49, 0.35], sides: [left],
     layers: 2, dummy_layers: 2}
  # The bed runs on under the piston (from x = -0.05 m), so the piston slides
  # over it and the corner between them stays closed.
  - {name: tank, kind: wall, shape: wall, min: [-0.05, 0], max: [2.49, 0.35], sides: [right, bottom],
     layers: 2, dummy_layers: 2}
probes:
  # The free surface at the far wall (its first layer is at x = 2.50 m), where
  # the clapotis of a breakwater would stand; and the force of the water on
  # the far wall and bed (N/m). docs/fluid.md, "Probes".
  - {name: gauge_far_wall, type: gauge, x: 2.485, every: 0.01}
  - {name: force_tank, type: body, region: tank, field: fluid_force, every: 0.01}
physics:
  - fluid:
      solver: cg_ic
      tolerance: 1.0e-8
      source: classic
      relaxation: 0.2
      # Stability options (docs/fluid.md): with them the gauge height is within
      # ~5% of linear theory; without them 21-68% (particle noise of the order
      # of the orbital velocity).
      gradient: gc_minimum    # Eq. (11) with the corrective matrix (Khayyer & Gotoh 2011)
      hyperviscosity: 4.0e-7  # m^4/s: damps 2-spacing noise at ~57 1/s, the 1.1 m wave at 4e-4 1/s
      moving_walls:
        - {region: piston, motion: piston, amplitude: 0.01, period: 1.0, phase: two_pi, ramp: 1.0}
      checks:
        wave:
          gauge_x: 1.0         # m from the piston's rest position (fluid starts at x = 0)
          depth: 0.15          # m
          floor_y: -0.005      # the bed surface
          window_from: 2.6     # s: after the ramp (1 s) and the travel to the gauge (~1.1 s)
          window_to: 4.0       # s: before the reflection from the far wall (~4.3 s)
          tolerance: 0.10
