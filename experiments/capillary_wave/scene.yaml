# Standing capillary wave between two layers in a closed box (docs/cases.md 3.10): no gravity,
# heavy fluid below y = h1 + a0 cos(pi x / L), light fluid above, in [0, L] x [0, H],
# L = 1 m, H = 2 m, h1 = h2 = 1 m (k h = pi: deep to 0.4 % in omega^2), a0 = 0.04 m (a0 k = 0.126),
# sigma = 100 N/m, both fluids of kinematic viscosity nu = 0.01 m^2/s (Laplace number
# La = sigma rho1 L / mu1^2 = 1000), free-slip walls, from rest.
# Reference (interfacial_wave): the first sloshing mode k = pi / L, linear and inviscid
#   omega0^2 = sigma k^3 / (rho1 coth(k h1) + rho2 coth(k h2))      (period 3.5767 s at 1000:1),
# and with viscosity the normal mode of Prosperetti (1981) for two unbounded fluids of equal
# kinematic viscosity (the least-damped root of his quartic): period 3.644 s, damping 0.163 1/s.
# This file is the CI size (d = 0.025 m, 40 x 80 = 3200 particles), two periods at 1000:1.
#   --set fluids.1.density=999 --set fluids.1.viscosity=9.99 --set time.end=10.5   1000:999
#   --set interface.model=plain_multiphase
#   --set resolution=0.0125                            (1/n keeps the box a whole number of d)
#   --set lattice.stream_function=0                    the plain lattice: the interface a staircase
name: capillary_wave
description: "Standing capillary wave 1000 / 1, sigma = 100 N/m, nu = 0.01 m^2/s, closed 1 m x 2 m box, a0 = 0.04 m, d = 0.025 m"
resolution: 0.025                  # d [m]
lattice:
  # The lattice bent so that its row y = 1 follows the interface (an area-keeping flow,
  # docs/scene-reference.md): a smooth interface at exactly a0 instead of a staircase.
  stream_function: "-0.04/pi*sin(pi*x)*sin(pi*y/2)"   # psi [m^2] = -(a0 / k) sin(k x) sin(pi y / H)
domain:                            # the box and its wall particles [m]
  min: [-0.15, -0.15]
  max: [1.15, 2.15]
fluids:
  - name: heavy                    # below
    density: 1000.0                # [kg/m^3]
    viscosity: 10.0                # [Pa s]: nu = 0.01 m^2/s
    region: {expression: "y < 1 + 0.04*cos(pi*x)", bounds: {min: [0.0, 0.0], max: [1.0, 2.0]}}
  - name: light                    # above
    density: 1.0                   # [kg/m^3]
    viscosity: 0.01                # [Pa s]: the same kinematic viscosity
    region: {expression: "y >= 1 + 0.04*cos(pi*x)", bounds: {min: [0.0, 0.0], max: [1.0, 2.0]}}
walls:
  - box: {min: [0.0, 0.0], max: [1.0, 2.0]}
    sides: [left, right, bottom, top]
    free_slip: [left, right, bottom, top]
effects:
  viscosity: {}
  surface_tension: {sigma: 100.0}  # [N/m]
interface:
  model: fip
solver:
  method: BICGSTAB
  preconditioner: muelu
  tolerance: 1.0e-10
time:
  end: 7.2                         # two periods [s]
  courant: 0.1
output:
  every: 0.05                      # [s]
reference:
  type: interfacial_wave
