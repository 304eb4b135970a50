# expect: materials.water.type: required key 'type' is missing
# line: 8
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
materials:
  water:
    density: 1000
