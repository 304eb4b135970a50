# expect: domain max must be greater than min
# line: 6
spacing: 0.1
domain:
  min: [2, 2]
  max: [-1, -1]
time: {end: 1, dt: 0.01}
