# Single-phase dam break at benchmark scale (Koshizuka & Oka 1996 geometry, 1 m x 2 m column in a
# 4 m x 3 m tank). d = 0.005 m gives 200 x 400 = 80,000 fluid particles (~83,600 with walls);
# use --set resolution=... to scale (1/225 m: --set resolution=0.0044444444444, 101,250 fluid particles;
# d must divide the 4 m x 3 m tank to ~1e-6, so give it to that many digits).
# Used for per-stage timing (docs/performance.md); reference: the front against Martin & Moyce.
name: dam_break_large
description: "Dam break, a = 1 m, d = 0.005 m (80k fluid particles)"
resolution: 0.005                  # d [m]
domain:
  min: [-0.1, -0.1]
  max: [4.1, 8.0]                  # open top: the run-up jet at the far wall rises above 4 m
fluids:
  - name: water
    density: 1000.0                # [kg/m^3]
    viscosity: 1.0e-3              # [Pa s]
    region: {rectangle: {min: [0.0, 0.0], max: [1.0, 2.0]}}
walls:
  - box: {min: [0.0, 0.0], max: [4.0, 3.0]}
    sides: [left, right, bottom]
effects:
  gravity: {g: [0.0, -9.81]}       # [m/s^2]
  viscosity: {}
interface:
  model: single_phase
solver:
  method: BICGSTAB
  preconditioner: muelu
  tolerance: 1.0e-8
time:
  end: 1.0                         # [s]
  courant: 0.1
output:
  every: 0.1                       # [s]
reference:
  type: martin_moyce
  column_width: 1.0                # a [m]
