# expect: Poisson's ratio 0.5 is not allowed
# line: 8
# set: materials.steel.poisson=0.5
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
materials:
  steel: {type: elastic, young: 2.0e11, poisson: 0.3}
