# Gas-liquid dam break (docs/cases.md 3.4; Colagrossi & Landrini 2003 geometry at prototype
# scale, the FIP paper's Fig. 4), written by experiments/gas_liquid_dam_break/make_scene.py
#   --height 10 --resolution 0.25 --end 10
# Water column 2H x H = 20 m x 10 m in a tank 53.75 m x 30 m (5.366 H and 3 H
# rounded to whole spacings), air (1 kg/m^3)
# everywhere else up to y = 3H, walls left, right and bottom, open top (the air's top is a
# free surface). Gas incompressible, no surface tension, no viscosity. Probe on the impact wall
# at y = 0.2 H. No published data: the reference tracks the water front and the time it
# reaches the far wall; --set interface.model=single_phase drops the air (the FIP paper's top row).
name: gas_liquid_dam_break
description: "Gas-liquid dam break, H = 10 m, d = 0.25 m, 1000 / 1"
resolution: 0.25                  # d [m]
domain:
  min: [-1, -1]
  max: [54.75, 40]
fluids:
  - name: water
    density: 1000  # [kg/m^3]
    region: {rectangle: {min: [0.0, 0.0], max: [20, 10]}}
  - name: air
    density: 1     # [kg/m^3]
    region: {difference: [{rectangle: {min: [0.0, 0.0], max: [53.75, 30]}}, {rectangle: {min: [0.0, 0.0], max: [20, 10]}}]}
walls:
  - box: {min: [0.0, 0.0], max: [53.75, 35]}
    sides: [left, right, bottom]
effects:
  gravity: {g: [0.0, -9.81]}     # [m/s^2]
interface:
  model: fip
solver:
  method: BICGSTAB
  preconditioner: muelu
  tolerance: 1.0e-8
time:
  end: 10                   # [s]
  courant: 0.1
output:
  every: 0.1               # [s]
reference:
  type: liquid_front
  column_width: 20          # the column's length 2H [m]: front_Z = x_front / 2H
  probe: [53.75, 2]  # impact wall, y = 0.2 H [m]
