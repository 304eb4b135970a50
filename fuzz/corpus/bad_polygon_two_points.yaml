# expect: has 2 points; expected a list of at least 3 points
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
    points: [[0, 0], [1, 0]]
