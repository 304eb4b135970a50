# expect: time.dt: required key 'dt' is missing
# line: 6
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time:
  end: 1
