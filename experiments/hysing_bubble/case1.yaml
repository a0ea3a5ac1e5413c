# Hysing et al. (2009) rising-bubble benchmark, test case 1 (README.md): a bubble of radius
# 0.25 m at (0.5, 0.5) m in a 1 m x 2 m column of a ten times denser, ten times more viscous
# liquid, from rest, under g = 0.98 m/s^2 with sigma = 24.5 N/m (Re = 35, Eo = 10). No-slip top
# and bottom, free-slip sides; to t = 3 s. The benchmark's quantities: the bubble's centroid,
# circularity and mean rise velocity, against the paper's reference values.
#
# Resolution: d = 1/80 m here (R = 20 d, 12,800 particles); --set resolution=0.025 (R = 10 d)
# or 0.00625 (R = 40 d). Treatment: --set interface.model=fip.
name: hysing_case1
description: "Hysing rising bubble, test case 1: 1000/100, mu 10/1, sigma 24.5, d = R / 20"
resolution: 0.0125                 # d [m]
fluids:
  - name: liquid
    density: 1000.0                # rho_1 [kg/m^3]
    viscosity: 10.0                # mu_1 [Pa s]
    region: {difference: [{rectangle: {min: [0.0, 0.0], max: [1.0, 2.0]}}, {circle: {center: [0.5, 0.5], radius: 0.25}}]}
  - name: bubble
    density: 100.0                 # rho_2 [kg/m^3]
    viscosity: 1.0                 # mu_2 [Pa s]
    region: {circle: {center: [0.5, 0.5], radius: 0.25}}
walls:
  - box: {min: [0.0, 0.0], max: [1.0, 2.0]}
    sides: [left, right, bottom, top]
    free_slip: [left, right]
effects:
  gravity: {g: [0.0, -0.98]}       # [m/s^2]
  # across: the viscous stress acts between the phases as well (the benchmark's equations have one
  # velocity field with a continuous stress), every treatment's default, written here because
  # the benchmark depends on it; within leaves the interface free of shear and the bubble rises
  # too slowly (docs/results-surface-tension.md)
  viscosity: {phases: across}
  surface_tension: {sigma: 24.5}   # [N/m]
scheme:
  # split DS: the default DS's velocity kicks, cap d_DS / dt, grow as the capillary step shrinks
  # and stall the bubble (docs/results-surface-tension.md); --set scheme.stabilisation=ds for it
  stabilisation: ds_split
interface:
  model: plain_multiphase
solver:
  method: BICGSTAB
  preconditioner: muelu
  tolerance: 1.0e-10
time:
  end: 3.0                         # [s]
  courant: 0.1
output:
  every: 0.1                       # [s]
reference:
  type: rising_bubble
  benchmark: hysing_1
