# expect: YAML syntax error
# line: 4
spacing 0.1
domain: {min: [-1, -1], max: [2, 2]}
