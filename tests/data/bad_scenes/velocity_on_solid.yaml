# expect: this region is of kind solid: walls move by physics.fluid.moving_walls, and a solid starts at rest (or from its static deflection, physics.solid.initial); remove it
# line: 11
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
materials:
  water: {type: fluid}
  steel: {type: elastic, young: 2.0e11, poisson: 0.3}
regions:
  - {name: beam, kind: solid, material: steel, shape: rectangle, min: [0, 0], max: [0.5, 0.5],
     velocity: [0, -0.1]}
