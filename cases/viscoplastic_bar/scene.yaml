# Visco-plastic tensile bar (paper §5.1, Fig. 10-11; issue 3). Units: mm, N, day.
# Bar 2.5 mm wide (x) and 10 mm long (y), top (y = 10) fixed, bottom loaded with a
# uniform 30 N/mm^2 pulling down. E = 10000 N/mm^2, nu = 0, H = 0,
# gamma = 0.001 per (N/mm^2) per day (Eq. 25 with gamma per stress per time).
# The paper gives no yield stress for this bar: sigma_Y = 20 N/mm^2 is chosen (< 30).
# "Fixed at the top" is a sliding support: u_y = 0 on the top row and u_x = 0 at its
# centre particle only, so that the bar is under the uniform uniaxial stress the
# analytic u(t) = l [sigma/E + gamma (sigma - sigma_Y) t] assumes (the visco-plastic flow
# contracts the bar sideways). Check: |u_y| of the bottom centre within 1 % of it at
# every step.
# Spacing 0.25 mm (11 x 41 = 451 particles; the paper gives no count), surface: trapezoid
# and distribution: consistent as in cases/cantilever (docs/solid.md): max error 0.66 %
# (0.35 % at spacing 0.125; the paper's literal model: 10.5 % and 5.3 %).
name: viscoplastic_bar
description: visco-plastic bar under constant load against u(t) = l[s/E + g(s - sY)t] (paper Fig. 10-11)
spacing: 0.25
domain: {min: [-1, -1], max: [3.5, 11]}
time: {end: 1.0, dt: 0.05}
materials:
  bar: {type: viscoplastic, density: 1.0, young: 10000, poisson: 0.0, yield_stress: 20, fluidity: 0.001,
        hardening: 0}
regions:
  - {name: bar, kind: solid, material: bar, shape: rectangle, min: [0, 0], max: [2.5, 10]}
physics:
  - solid:
      scheme: static
      re: 3.0
      surface: trapezoid
      boundaries:
        - {type: fixed, components: y, box: {min: [0, 10], max: [2.5, 10]}}
        - {type: fixed, components: x, at: [1.25, 10]}
        - {type: traction, box: {min: [0, 0], max: [2.5, 0]}, value: [0, -30], distribution: consistent}
      checks:
        # E, gamma and sigma_Y of the reference are the bar material's.
        creep_bar: {length: 10, stress: 30, at: [1.25, 0], component: y, tolerance: 0.01}
