# The CLI tests' column with its wall listed twice (refused: the walls overlap).
name: cli_duplicate_wall
description: "Hydrostatic water column, 0.2 m x 0.1 m, d = 0.01 m"
resolution: 0.01
fluids:
  - name: water
    density: 1000.0
    region: {rectangle: {min: [0.0, 0.0], max: [0.2, 0.1]}}
walls:
  - box: {min: [0.0, 0.0], max: [0.2, 0.2]}
    sides: [left, right, bottom]
  - box: {min: [0.0, 0.0], max: [0.2, 0.2]}
    sides: [left, right, bottom]
effects:
  gravity: {g: [0.0, -9.81]}
time:
  end: 0.01
output:
  every: 0.0
  vtu: false
reference:
  type: hydrostatic
