# expect: 3 is outside the domain's x range [-1, 2]; move the gauge inside
# line: 11
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
materials:
  water: {type: fluid}
regions:
  - {name: block, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [0.5, 0.5]}
probes:
  - {name: g, type: gauge, x: 3}
