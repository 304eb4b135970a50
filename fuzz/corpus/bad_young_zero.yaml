# expect: young: 0 Pa is out of range; expected a number in (0, inf) Pa
# line: 9
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
materials:
  rubber:
    type: elastic
    young: 0
    poisson: 0.3
