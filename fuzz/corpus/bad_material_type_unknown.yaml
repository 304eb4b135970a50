# expect: 'sand' is not allowed; expected one of: fluid, elastic, viscoplastic
# line: 8
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
materials:
  sand:
    type: sand
