# expect: 'viscosity' does not apply to a material of type 'elastic'
# line: 11
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
materials:
  rubber:
    type: elastic
    young: 1.0e6
    poisson: 0.3
    viscosity: 1.0e-6
