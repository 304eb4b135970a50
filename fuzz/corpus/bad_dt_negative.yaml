# expect: time.dt: -0.001 s is out of range
# line: 7
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time:
  end: 1
  dt: -0.001
