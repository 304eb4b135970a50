# expect: materials: expected a map
# line: 6
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
materials: [water, steel]
