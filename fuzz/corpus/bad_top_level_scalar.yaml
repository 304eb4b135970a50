# expect: top level of a scene must be a map
# line: 3
just some words
