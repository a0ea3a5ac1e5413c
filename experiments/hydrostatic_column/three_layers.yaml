# Three-layer hydrostatic column: heavy (1000 kg/m^3) below y = 0.34 m, a middle fluid (100)
# up to 0.66 m, light (1) up to 1 m, open top, 1 m wide tank, 2 s at rest. Two interfaces
# with density jumps of 10 and 100. Reference: the layered hydrostatic pressure,
# p(y) = g * integral_y^{y_s} rho (app/references/hydrostatic_reference.hpp).
#   --set walls.0.sides=[left,right,bottom,top] --set walls.0.box.max=[1.0,1.0]   closed tank
#   --set interface.model=plain_multiphase --set interface.options.interface_coefficient=interface_aware
name: hydrostatic_three_layers
description: "Three-layer hydrostatic column, 1000 / 100 / 1 kg/m^3, 1 m x 1 m, d = 0.02 m, 2 s"
resolution: 0.02                   # d [m]
domain:
  min: [-0.07, -0.07]
  max: [1.07, 1.2]
fluids:
  - name: heavy
    density: 1000.0                # [kg/m^3]
    region: {rectangle: {min: [0.0, 0.0], max: [1.0, 0.34]}}
  - name: middle
    density: 100.0                 # [kg/m^3]
    region: {rectangle: {min: [0.0, 0.34], max: [1.0, 0.66]}}
  - name: light
    density: 1.0                   # [kg/m^3]
    region: {rectangle: {min: [0.0, 0.66], max: [1.0, 1.0]}}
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
