# expect: time.ende: unknown key 'ende' (did you mean 'end'?)
# line: 6
# set: time.ende=2
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
