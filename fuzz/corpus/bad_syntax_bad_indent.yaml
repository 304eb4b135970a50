# expect: YAML syntax error
# line: 6
spacing: 0.1
time:
  end: 1
 dt: 0.01
