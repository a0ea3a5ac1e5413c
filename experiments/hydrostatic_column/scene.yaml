# Two-phase hydrostatic column (docs/cases.md 3.1): heavy fluid below y = 0.5 m, light fluid
# above, up to y = 1 m, open top, 1 m wide tank, 2 s at rest. Reference: the layered
# hydrostatic pressure, p = rho_l g (y_s - y) above the interface and
# rho_l g (y_s - 0.5) + rho_h g (0.5 - y) below (app/references/hydrostatic_reference.hpp).
# docs/cases.md runs it at d = 0.01 m for 10 s; the default here is the CI size, d = 0.02 m.
#   --set fluids.1.density=100          ratio 1:10 instead of 1:1000
#   --set interface.model=plain_multiphase | single_phase
#   --set "walls.0.sides=[left, right, bottom, top]" --set "walls.0.box.max=[1.0, 1.0]"   closed tank
#     (no free surface: the gauge fixes the pressure constant, docs/method.md section 14)
# three_layers.yaml: the same tank with 1000 / 100 / 1 kg/m^3.
name: hydrostatic_column
description: "Two-phase hydrostatic column, 1000 / 1 kg/m^3, 1 m x 1 m, d = 0.02 m, 2 s"
resolution: 0.02                   # d [m]
domain:
  min: [-0.07, -0.07]
  max: [1.07, 1.2]
fluids:
  - name: water
    density: 1000.0                # [kg/m^3]
    region: {rectangle: {min: [0.0, 0.0], max: [1.0, 0.5]}}
  - name: air
    density: 1.0                   # [kg/m^3]
    region: {rectangle: {min: [0.0, 0.5], max: [1.0, 1.0]}}
walls:
  - box: {min: [0.0, 0.0], max: [1.0, 1.2]}
    sides: [left, right, bottom]
effects:
  gravity: {g: [0.0, -9.81]}       # [m/s^2]
interface:
  model: fip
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
