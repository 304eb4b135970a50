# expect: key 'water' appears twice in this map
# line: 8
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
materials:
  water: {type: fluid}
  water: {type: fluid, density: 998}
