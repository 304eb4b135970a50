# expect: the scene is empty
# line: 1
