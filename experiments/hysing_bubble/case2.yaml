# Hysing et al. (2009) rising-bubble benchmark, test case 2 (README.md): the same column and
# bubble as test case 1 with a thousand times lighter, hundred times less viscous bubble and a
# weaker surface tension (rho 1000 / 1, mu 10 / 0.1, sigma 1.96 N/m: Re = 35, Eo = 125), to
# t = 3 s. The bubble develops thin skirts that break off after about t = 2.4 s in the paper's
# finest runs; the three groups agree up to the break-up and differ after it.
#
# Resolution: d = 1/80 m here (R = 20 d); --set resolution=0.025 (R = 10 d).
# Treatment: --set interface.model=fip.
name: hysing_case2
description: "Hysing rising bubble, test case 2: 1000/1, mu 10/0.1, sigma 1.96, d = R / 20"
resolution: 0.0125                 # d [m]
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
  viscosity: {}
  surface_tension: {sigma: 1.96}   # [N/m]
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
