# expect: time.end: 0 s is out of range
# line: 6
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time:
  end: 0
  dt: 0.01
