# expect: 'field' does not apply to a probe of type 'gauge'
# line: 15
spacing: 0.1
domain: {min: [-1, -1], max: [2, 2]}
time: {end: 1, dt: 0.01}
materials:
  water: {type: fluid}
regions:
  - {name: block, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [0.5, 0.5]}
probes:
  - name: g
    type: gauge
    x: 0.25
    # a gauge measures the free surface; it samples no field
    field: pressure
