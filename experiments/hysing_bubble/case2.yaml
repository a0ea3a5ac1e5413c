# Hysing et al. (2009) rising-bubble benchmark, test case 2 (README.md): the same column and
# bubble as test case 1 with a thousand times lighter, hundred times less viscous bubble and a
# weaker surface tension (rho 1000 / 1, mu 10 / 0.1, sigma 1.96 N/m: Re = 35, Eo = 125), to
# t = 3 s. The bubble develops thin skirts that break off after about t = 2.4 s in the paper's
# finest runs; the three groups agree up to the break-up and differ after it.
#
# Resolution: d = 1/40 m here (R = 10 d, 3,200 particles, about 3 minutes); R = 20 d with
# --set resolution=0.0125 --set solver.tolerance=1.0e-8 (below).
# Treatment: --set interface.model=fip.
name: hysing_case2
description: "Hysing rising bubble, test case 2: 1000/1, mu 10/0.1, sigma 1.96, d = R / 10"
resolution: 0.025                  # d [m]
fluids:
  - name: liquid
    density: 1000.0                # rho_1 [kg/m^3]
    viscosity: 10.0                # mu_1 [Pa s]
    region: {difference: [{rectangle: {min: [0.0, 0.0], max: [1.0, 2.0]}}, {circle: {center: [0.5, 0.5], radius: 0.25}}]}
  - name: bubble
    density: 1.0                   # rho_2 [kg/m^3]
    viscosity: 0.1                 # mu_2 [Pa s]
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
  surface_tension: {sigma: 1.96}   # [N/m]
scheme:
  # split DS: the default DS's velocity kicks, cap d_DS / dt, grow as the capillary step shrinks
  # and stall the bubble (docs/results-surface-tension.md); --set scheme.stabilisation=ds for it
  stabilisation: ds_split
interface:
  model: plain_multiphase
solver:
  method: BICGSTAB
  preconditioner: muelu
  # at R = 20 d the closed domain's first solve stalls at a true relative residual of 3e-9
  # (BiCGStab's updated residual says 2e-10), and 1e-10 breaks the run in its first step, saying
  # so: run it with --set solver.tolerance=1.0e-8
  tolerance: 1.0e-10
time:
  end: 3.0                         # [s]
  courant: 0.1
output:
  every: 0.1                       # [s]
reference:
  type: rising_bubble
