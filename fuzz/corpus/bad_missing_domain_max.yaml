# expect: domain.max: required key 'max' is missing
# line: 5
spacing: 0.1
domain:
  min: [-1, -1]
time: {end: 1, dt: 0.01}
