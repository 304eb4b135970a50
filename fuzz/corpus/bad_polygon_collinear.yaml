# expect: the polygon has zero area
# line: 14
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
materials:
  water: {type: fluid}
  steel: {type: elastic, young: 2.0e11, poisson: 0.3}
regions:
  - name: p
    kind: solid
    material: steel
    shape: polygon
    points: [[0, 0], [0.5, 0.5], [1, 1]]
