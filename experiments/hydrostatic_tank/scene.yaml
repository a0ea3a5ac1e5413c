# Hydrostatic tank, single phase: water at rest in an open tank for 2 s.
# Reference: p = rho g (y_s - y) with y_s the height of the top particle layer
# (app/references/hydrostatic_reference.hpp). The domain box is the tank with its wall
# layers, so the run guard stops the run if any particle leaves the tank.
name: hydrostatic_tank
description: "Water at rest, 0.5 m x 0.5 m, d = 0.0125 m (40 x 40 particles), 2 s"
resolution: 0.0125                 # d [m]
domain:                            # the tank and its 3 wall layers, 0.1 m headroom [m]
  min: [-0.04, -0.04]
  max: [0.54, 0.6]
fluids:
  - name: water
    density: 1000.0                # [kg/m^3]
    viscosity: 1.0e-3              # [Pa s]
    region: {rectangle: {min: [0.0, 0.0], max: [0.5, 0.5]}}
walls:
  - box: {min: [0.0, 0.0], max: [0.5, 0.6]}
    sides: [left, right, bottom]
effects:
  gravity: {g: [0.0, -9.81]}       # [m/s^2]
  viscosity: {}
interface:
  model: single_phase
solver:
  method: BICGSTAB
  preconditioner: muelu
  tolerance: 1.0e-10
time:
  end: 2.0                         # [s]
  courant: 0.1
output:
  every: 0.1                       # [s]
reference:
  type: hydrostatic
