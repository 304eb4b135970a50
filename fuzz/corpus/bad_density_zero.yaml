# expect: density: 0 kg/m^3 is out of range
# line: 9
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
materials:
  water:
    type: fluid
    density: 0
