# expect: is longer than time.end
# line: 7
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time:
  end: 0.1
  dt: 0.5
