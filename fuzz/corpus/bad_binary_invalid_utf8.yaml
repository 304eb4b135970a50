# expect: invalid UTF-8
# line: 4
spacing: 0.1
name: café
