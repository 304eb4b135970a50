# expect: scene name '.tmp-a' names its files (NAME.pvd, vtk/NAME_*.vtu): use only letters, digits, '_', '-' and '.', not first, e.g. '_tmp-a'
# line: 3
name: .tmp-a
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
materials:
  water: {type: fluid}
  steel: {type: elastic, young: 2.0e11, poisson: 0.3}
regions:
  - {name: block, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [0.5, 0.5]}
