# expect: it is smaller than the spacing
# line: 10
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
materials:
  water: {type: fluid}
  steel: {type: elastic, young: 2.0e11, poisson: 0.3}
regions:
  - {name: dot, kind: solid, material: steel, shape: disk, center: [0.05, 0.05], radius: 0.02}
