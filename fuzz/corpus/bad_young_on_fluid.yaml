# expect: 'young' does not apply to a material of type 'fluid'
# line: 9
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
materials:
  water:
    type: fluid
    young: 1.0e6
