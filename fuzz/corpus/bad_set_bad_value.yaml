# expect: spacing: -1 m is out of range
# line: 4
# set: spacing=-1
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
