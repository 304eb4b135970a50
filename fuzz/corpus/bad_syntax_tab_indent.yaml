# expect: YAML syntax error
# line: 5
spacing: 0.1
time:
	end: 1
