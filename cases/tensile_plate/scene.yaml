# Tensile plate (paper §4.1, Fig. 3-4; issue 3). 32 x 32 plate, 17 x 17 = 289
# particles (spacing 2), re = 3.0 l0, E = 1e7, nu = 0.3, plane stress. Normal traction
# sigma0 (1 - (y/16)^2), sigma0 = 1000 (Eq. 30), on x = 0 and x = 32, scaled so that
# each edge's resultant is the exact integral 4/3 * 16 * sigma0 = 21333.33.
# The centre particle (16, 0) is fixed. That leaves one rigid rotation free: it is
# removed by fixing u_y of the particle (32, 0) as well. The symmetric solution has
# u_y = 0 on the whole line y = 0, so this constraint carries no reaction and does not
# change it (the discrete system is symmetric about y = 0 and x = 16).
# Check: ux, uy on x = 32 against ../../../shared/refdata/tensile_plate_fe_reference.csv,
# max error <= 3 % of max ux.
# surface: ghost as in cases/cantilever (docs/solid.md): ghost particles beyond the loaded
# sides carry the parabolic traction and beyond the free sides the zero traction, so that
# the load is data of the ghosts (`resultant` and `distribution` apply only to the other
# surface models). Max error 0.169 / 0.092 / 0.023 / 0.0042 % at 289 / 1089 / 4225 / 16641
# particles (this solution is not a polynomial, so it converges rather than being exact); the
# paper's literal model (`surface: literal`, `distribution: edge`) 3.41 / 1.24 / 0.44 %,
# `surface: trapezoid` with `distribution: consistent` 4.75 / 1.83 / 0.58 %.
name: tensile_plate
description: tensile plate with parabolic end load against a converged FE reference (paper Fig. 3-4)
spacing: 2.0
domain: {min: [-4, -20], max: [36, 20]}
time: {end: 1.0, dt: 1.0}
materials:
  plate: {type: elastic, density: 1.0, young: 1.0e7, poisson: 0.3}
regions:
  - {name: plate, kind: solid, material: plate, shape: rectangle, min: [0, -16], max: [32, 16]}
physics:
  - solid:
      scheme: static
      re: 3.0
      surface: ghost
      boundaries:
        - {type: fixed, at: [16, 0]}
        - {type: fixed, components: y, at: [32, 0]}
        - {type: traction, box: {min: [0, -16], max: [0, 16]}, value: [-1000, 0], profile: parabolic,
           resultant: [-21333.333333333333, 0]}
        - {type: traction, box: {min: [32, -16], max: [32, 16]}, value: [1000, 0], profile: parabolic,
           resultant: [21333.333333333333, 0]}
      checks:
        fe_reference: {file: ../../../shared/refdata/tensile_plate_fe_reference.csv, x: 32, origin: [16, 0],
                       tolerance: 0.03}
