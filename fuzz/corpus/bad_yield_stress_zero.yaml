# expect: yield_stress: 0 Pa is out of range
# line: 11
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
materials:
  clay:
    type: viscoplastic
    young: 1.0e6
    poisson: 0.3
    yield_stress: 0
    fluidity: 0.001
