# The full oscillating-drop case of docs/cases.md 3.2: d = 0.01 m (~31,400 particles), 30 s.
# Same physics as scene.yaml; the shifting coefficient is 5 (at d = 0.02 m the default 2 let
# particles cluster at the tips of the light annulus by t = 0.6 s; 5 kept them apart and met
# every bound of the one-period check there; docs/results-multiphase.md), and the outward part
# of the shift is dropped on the free surface only (shifting_normal: surface).
name: oscillating_drop_full
description: "Oscillating drop 1000 / 1, R = 1 m, d = 0.01 m, 30 s"
resolution: 0.01                   # d [m]
domain:
  min: [-2.5, -2.5]
  max: [2.5, 2.5]
lattice:
  origin: [0.005, 0.005]
fluids:
  - name: core
    density: 1000.0                # [kg/m^3]
    region: {circle: {center: [0.0, 0.0], radius: 0.5}}
  - name: annulus
    density: 1.0                   # [kg/m^3]
    region: {difference: [{circle: {center: [0.0, 0.0], radius: 1.0}}, {circle: {center: [0.0, 0.0], radius: 0.5}}]}
initial_velocity: {type: strain, rate: 1.0, center: [0.0, 0.0]}   # A0 [1/s]
scheme:
  h_over_d: 2.0
  stabilisation: none
  shifting: fickian
  shifting_coefficient: 5.0
  shifting_normal: surface         # near_surface breaks FIP here at 1.54 s, surface at 6.86 s (docs/method.md section 9)
effects:
  central_force: {omega: 1.0, center: [0.0, 0.0]}                  # Omega [1/s]
interface:
  model: fip
solver:
  method: BICGSTAB
  preconditioner: muelu
  tolerance: 1.0e-10
time:
  end: 30.0                        # [s]
  courant: 0.1
output:
  every: 0.5                       # [s]
reference:
  type: drop_ellipse
