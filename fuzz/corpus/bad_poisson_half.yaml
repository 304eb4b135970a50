# expect: Poisson's ratio 0.5 is not allowed: nu = 0.5 is an incompressible solid
# line: 7
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
materials:
  rubber: {type: elastic, young: 1.0e6, poisson: 0.5}
