# Dam break (Koshizuka & Oka 1996): a water column L wide and 2L high against
# the left wall of a tank collapses. Check: the leading edge on the floor,
# Z = z/L against T = t sqrt(2 g / L), within 5% RMS of the Koshizuka & Oka
# (1996) curve for T <= 3 (refdata), and within 3% of their MPS front (also_against
# below; docs/fluid.md, "Which Koshizuka & Oka curve"). Coarse (L = 0.1 m, l0 = L/20: 800 fluid
# particles) so that the regression test runs in seconds.
name: dam_break
description: collapse of a water column L x 2L (Koshizuka & Oka 1996)
spacing: 0.005           # m, L/20
domain: {min: [-0.05, -0.05], max: [0.55, 0.35]}
body_force: [0, -9.81]   # m/s^2
time: {end: 0.25, dt: 0.001}   # T = 3 at t = 0.214 s; adaptive dt below caps the Courant number
output: {every: 0.02}
materials:
  water: {type: fluid, density: 1000, viscosity: 1.0e-6}
regions:
  # Lattice points x = 0 .. L - l0, y = 0 .. 2L - l0: 20 x 40 particles, each
  # carrying an l0 x l0 square, fill [-l0/2, L - l0/2] x [-l0/2, 2L - l0/2].
  - {name: water, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [0.095, 0.195]}
  - {name: tank, kind: wall, shape: wall, min: [0, 0], max: [0.5, 0.3], sides: [left, right, bottom],
     layers: 2, dummy_layers: 2}
physics:
  - fluid:
      solver: cg_ic
      tolerance: 1.0e-8
      source: classic
      relaxation: 0.2      # 1.0 blows up at t = 0.06 s (docs/fluid.md)
      dt: {mode: adaptive, courant: 0.2}
      checks:
        dam_break:
          reference: ../../../shared/refdata/dam_break_koshizuka_oka_1996.csv
          column_width: 0.1   # L, m
          wall_x: -0.0025     # the left wall's surface, half a spacing in front of its first layer
          floor_y: 0.0        # the bottom fluid row; the front is sought within 2 l0 above it
          t_max: 3.0
          tolerance: 0.05
          # A second curve: Koshizuka & Oka's own MPS front (digitised in PySPH,
          # this folder's CSV). 3%: the digitising of a printed figure (its points
          # scatter about 1% of Z about a smooth curve) plus the front's
          # resolution (l0/2 = 0.025 L, about 1% of Z at T = 1.5-3). Measured 0.8%.
          also_against:
            - {name: koshizuka_oka_mps, reference: koshizuka_oka_1996_mps.csv, tolerance: 0.03}
