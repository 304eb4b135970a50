# expect: spacing: required key 'spacing' is missing
# line: 3
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
