# Rayleigh-Taylor instability in a closed box (README.md): heavy fluid on top of light fluid in
# [0, 1] x [0, 2] m, walls on all four sides, interface y = 1 - 0.15 sin(2 pi x), g = 1 m/s^2,
# the same kinematic viscosity nu = 1/420 m^2/s in both fluids (Re = sqrt(g L^3)/nu = 420 with
# L = 1 m), no surface tension. The geometry and numbers of the SPH benchmark of Cummins &
# Rudman (1999) and Grenier et al. (2009), at the CI size d = 1/50 m (50 x 100 = 5000 fluid
# particles). No exact solution: look at the interface (README.md).
#
# The closed box gives an all-Neumann pressure equation (p fixed only up to a constant): the
# run makes the right-hand side compatible and fixes the constant with the scene's `gauge`
# (default: p = 0 at the fluid particle nearest to the top centre; docs/method.md section 14).
#
# Density ratio (heavy : light; keep mu = rho nu so that Re stays 420):
#   1.8 (this file)  fluids.0: 1800 kg/m^3, 4.285714 Pa s   fluids.1: 1000 kg/m^3, 2.380952 Pa s
#   1000:100   --set fluids.0.density=1000 --set fluids.0.viscosity=2.380952
#              --set fluids.1.density=100  --set fluids.1.viscosity=0.2380952
#   1000:1     --set fluids.0.density=1000 --set fluids.0.viscosity=2.380952
#              --set fluids.1.density=1    --set fluids.1.viscosity=0.002380952
# Perturbation amplitude (both regions, so that they still tile the box):
#   --set 'fluids.0.region.expression=y >= 1 - 0.05*sin(2*pi*x)'
#   --set 'fluids.1.region.expression=y < 1 - 0.05*sin(2*pi*x)'
# Resolution: --set resolution=0.01 (the box stays a whole number of spacings for 1/n).
name: rayleigh_taylor_closed
description: "Rayleigh-Taylor, heavy 1800 over light 1000 kg/m^3, closed 1 m x 2 m box, Re = 420, d = 0.02 m"
resolution: 0.02                   # d = 1/50 [m]
domain:                            # the box and its wall particles [m]
  min: [-0.1, -0.1]
  max: [1.1, 2.1]
fluids:
  - name: heavy                    # on top
    density: 1800.0                # [kg/m^3]
    viscosity: 4.285714            # rho nu [Pa s]
    region: {expression: "y >= 1 - 0.15*sin(2*pi*x)", bounds: {min: [0.0, 0.0], max: [1.0, 2.0]}}
  - name: light                    # below
    density: 1000.0                # [kg/m^3]
    viscosity: 2.380952            # rho nu [Pa s]
    region: {expression: "y < 1 - 0.15*sin(2*pi*x)", bounds: {min: [0.0, 0.0], max: [1.0, 2.0]}}
walls:
  - box: {min: [0.0, 0.0], max: [1.0, 2.0]}
    sides: [left, right, bottom, top]
effects:
  gravity: {g: [0.0, -1.0]}        # [m/s^2]
  viscosity: {}
interface:
  model: fip
solver:
  method: BICGSTAB
  preconditioner: muelu
  tolerance: 1.0e-8
time:
  end: 5.0                         # t sqrt(g / L) = 5, the mushroom well developed [s]
  courant: 0.1
output:
  every: 0.1                       # [s]
reference:
  type: none
