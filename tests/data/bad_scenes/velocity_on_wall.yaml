# expect: regions[1].velocity: only a fluid region's particles start with a velocity, and this region is of kind wall: walls move by physics.fluid.moving_walls
# line: 12
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
materials:
  water: {type: fluid}
  steel: {type: elastic, young: 2.0e11, poisson: 0.3}
regions:
  - {name: block, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [0.5, 0.5]}
  - {name: tank, shape: wall, min: [0, 0], max: [1, 1], sides: [left, right, bottom],
     velocity: [1, 0]}
