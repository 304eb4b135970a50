# expect: domain: required key 'domain' is missing
# line: 3
spacing: 0.1
time: {end: 1, dt: 0.01}
