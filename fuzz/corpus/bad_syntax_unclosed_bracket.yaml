# expect: YAML syntax error: end of map flow not found
# line: 5
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]
time: {end: 1, dt: 0.01}
