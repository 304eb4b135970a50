# expect: probe name 'a/b' names its files (probes/NAME.csv): use only letters, digits, '_', '-' and '.', not first, e.g. 'a_b'
# line: 12
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
materials:
  water: {type: fluid}
  steel: {type: elastic, young: 2.0e11, poisson: 0.3}
regions:
  - {name: block, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [0.5, 0.5]}
probes:
  - {name: a/b, type: point, field: pressure, at: [0, 0]}
  - {name: a_b, type: point, field: pressure, at: [0.1, 0]}
