# Rayleigh-Taylor instability under a free surface (README.md): the closed.yaml case with the
# lid taken off. Heavy fluid on top of light fluid in a 1 m wide tank, walls left, right and
# bottom, interface y = 1 - 0.15 sin(2 pi x), the heavy layer's top at y = 2 m a free surface
# (p = 0 there), g = 1 m/s^2, the same kinematic viscosity nu = 1/420 m^2/s in both fluids
# (Re = 420), d = 1/50 m (5000 fluid particles). No exact solution: look at the interface and
# the free surface (README.md). Unlike the closed box, the free surface fixes the pressure
# level, so this runs with the solver as it is.
#
# Density ratio (heavy : light; keep mu = rho nu so that Re stays 420):
#   1.8 (this file)  fluids.0: 1800 kg/m^3, 4.285714 Pa s   fluids.1: 1000 kg/m^3, 2.380952 Pa s
#   1000:100   --set fluids.0.density=1000 --set fluids.0.viscosity=2.380952
#              --set fluids.1.density=100  --set fluids.1.viscosity=0.2380952
#   1000:1     --set fluids.0.density=1000 --set fluids.0.viscosity=2.380952
#              --set fluids.1.density=1    --set fluids.1.viscosity=0.002380952
# Perturbation amplitude (both regions, so that they still tile the layer):
#   --set 'fluids.0.region.expression=y >= 1 - 0.05*sin(2*pi*x)'
#   --set 'fluids.1.region.expression=y < 1 - 0.05*sin(2*pi*x)'
# Resolution: --set resolution=0.01 (tank and layers stay whole numbers of spacings for 1/n).
name: rayleigh_taylor_open
description: "Rayleigh-Taylor, heavy 1800 over light 1000 kg/m^3, 1 m wide open tank, free surface at 2 m, Re = 420, d = 0.02 m"
resolution: 0.02                   # d = 1/50 [m]
domain:                            # room above the free surface for its motion [m]
  min: [-0.1, -0.1]
  max: [1.1, 2.6]
fluids:
  - name: heavy                    # on top, up to the free surface y = 2 m
    density: 1800.0                # [kg/m^3]
    viscosity: 4.285714            # rho nu [Pa s]
    region: {expression: "y >= 1 - 0.15*sin(2*pi*x)", bounds: {min: [0.0, 0.0], max: [1.0, 2.0]}}
  - name: light                    # below
    density: 1000.0                # [kg/m^3]
    viscosity: 2.380952            # rho nu [Pa s]
    region: {expression: "y < 1 - 0.15*sin(2*pi*x)", bounds: {min: [0.0, 0.0], max: [1.0, 2.0]}}
walls:
  - box: {min: [0.0, 0.0], max: [1.0, 2.4]}                      # open top, 0.4 m above the surface [m]
    sides: [left, right, bottom]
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
  end: 5.0                         # [s]
  courant: 0.1
output:
  every: 0.1                       # [s]
reference:
  type: none
