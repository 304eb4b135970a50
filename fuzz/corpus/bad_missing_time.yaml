# expect: time: required key 'time' is missing
# line: 3
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
