# Creep crack (paper §5.2, Fig. 12-15; issue 3). Units: mm, N (MPa = N/mm^2), hour.
# Plate 320 (x) x 480 (y) x 1 mm with a central crack of 128 mm along y = 0 (no bond
# crosses it). E = 206 GPa = 206000 MPa, nu = 0.3, sigma_Y = 431 MPa.
# gamma: the paper gives 0.01 1/h, i.e. Eq. (25) with the over-stress normalised by sigma_Y;
# the code's fluidity is per stress per time, so fluidity = 0.01/431 1/(MPa h).
# Load: the paper gives no magnitude; a uniform 340 MPa pulls the top edge up and the
# bottom edge down (net-section stress 340 * 320/192 = 567 MPa > sigma_Y).
# Rigid modes: u_x = 0 on the column x = 0 (the symmetric solution has it) and u_y = 0 at
# one particle (removes the translation only; the load is self-balanced).
# Fracture: a bond breaks when its normal strain exceeds 2 % (documented criterion,
# docs/solid.md); the plate fails when it can no longer carry the load (t_f).
# The lattice is shifted by half a spacing in y so that the crack runs between rows.
# Output: OUT/solid_creep_crack.csv with Phi = 0.25 (zeta - zeta0)/zeta0 (Eq. 35) against
# t/t_f, zeta = crack-centre opening of the particles (0, -8) and (0, 8).
name: creep_crack
description: creep deformation and fracture of a centre-cracked plate (paper Fig. 12-15)
spacing: 16.0
lattice_origin: [0, 8]
domain: {min: [-200, -280], max: [200, 280]}
time: {end: 20.0, dt: 0.1}
output: {every: 1.0}
materials:
  steel: {type: viscoplastic, density: 7.85e-9, young: 206000, poisson: 0.3, yield_stress: 431,
          fluidity: 2.3201856148491879e-05, hardening: 0}
regions:
  - {name: plate, kind: solid, material: steel, shape: rectangle, min: [-160, -240], max: [160, 240]}
physics:
  - solid:
      scheme: static
      re: 3.0
      surface: trapezoid
      cracks:
        - {from: [-64, 0], to: [64, 0]}
      fracture: {max_strain: 0.02}
      boundaries:
        - {type: fixed, components: x, box: {min: [0, -240], max: [0, 240]}}
        - {type: fixed, components: y, at: [0, -232]}
        - {type: traction, box: {min: [-160, 232], max: [160, 232]}, value: [0, 340], distribution: consistent}
        - {type: traction, box: {min: [-160, -232], max: [160, -232]}, value: [0, -340], distribution: consistent}
      checks:
        creep_crack: {a: [0, -8], b: [0, 8]}
