# Two-fluid oscillating drop under a central force (Monaghan & Rafiee 2013; docs/cases.md 3.2):
# heavy core (rho 1000) inside r = 0.5 m, light annulus (rho 1) out to R = 1 m, free outer
# surface, no walls, no viscosity; f = -Omega^2 x; u = A0 x, v = -A0 y at t = 0.
# Exact: the boundaries stay ellipses with semi-axes (a, b) (outer) and (a, b) r/R (inner),
# period 4.8272 s and a_max = 1.93185 R at A0 = Omega = 1 (reference: drop_ellipse).
# docs/cases.md runs d = 0.01 m (~31,400 particles) to t = 30 s; this file is the CI size.
# Scheme choices for this case (docs/results-multiphase.md): the affine stretching of the
# lattice (x spacing up to 1.93 d at a_max) leaves h = 1.2 d with too few neighbours along the
# stretch, so h = 2 d; DS at 0.9 d fires on every pair the strain brings closer than 0.9 d and
# takes 25-45 % of the energy in one period, so no DS; Fickian shifting instead keeps the
# particles from clustering at the tips.
name: oscillating_drop
description: "Oscillating drop 1000 / 1, R = 1 m, d = 0.04 m, one period"
resolution: 0.04                   # d [m]
domain:                            # the drop stretches to 1.93 R [m]
  min: [-2.5, -2.5]
  max: [2.5, 2.5]
lattice:
  origin: [0.02, 0.02]             # (d/2, d/2): the lattice is symmetric about both axes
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
effects:
  central_force: {omega: 1.0, center: [0.0, 0.0]}                  # Omega [1/s]
interface:
  model: fip
solver:
  method: BICGSTAB
  preconditioner: muelu
  tolerance: 1.0e-10
time:
  end: 4.83                        # one period [s]
  courant: 0.1
output:
  every: 0.1                       # [s]
reference:
  type: drop_ellipse
