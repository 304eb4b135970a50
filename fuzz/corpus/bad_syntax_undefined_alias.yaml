# expect: YAML syntax error: the referenced anchor is not defined
# line: 5
spacing: &l0 0.1
domain: {min: [-1, -1], max: [2, 2]}
lattice_origin: [*l1, 0]
