# expect: YAML syntax error: illegal flow end
# line: 4
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]]}
