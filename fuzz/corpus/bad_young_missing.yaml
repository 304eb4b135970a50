# expect: materials.rubber.young: required key 'young' is missing
# line: 8
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
materials:
  rubber:
    type: elastic
    poisson: 0.3
