# Standing interfacial wave in a closed box (docs/cases.md 3.6): heavy fluid below
# y = h1 + a0 cos(pi x / L), light fluid above, walls on all four sides of [0, L] x [0, H],
# L = H = 1 m, h1 = h2 = 0.5 m, a0 = 0.04 m (a0 k = 0.126), released from rest, no viscosity.
# Exact (linear, inviscid; reference: interfacial_wave): the first sloshing mode k = pi / L,
#   omega^2 = g k (rho1 - rho2) / (rho1 coth(k h1) + rho2 coth(k h2)),
# period 1.1830 s at 1000:1, 1.3065 s at 1000:100, 5.1514 s at 1000:900, 1.1818 s with a free
# surface (single_phase drops the light fluid: omega^2 = g k tanh(k h1)). The run measures the
# mode's amplitude a(t) = (2 / L) sum_heavy V cos(k x) (exact for any interface shape: the
# integral of the heavy fluid's depth against the mode) and its period from the zero crossings.
# This file is the CI size (d = 0.025 m, 40 x 40 = 1600 particles), two periods at 1000:1.
#   --set fluids.1.density=100 --set time.end=2.62     1000:100
#   --set fluids.1.density=900 --set time.end=10.3     1000:900
#   --set interface.model=plain_multiphase | single_phase
#   --set resolution=0.0125                            (1/n keeps the box a whole number of d)
name: interfacial_wave
description: "Standing interfacial wave 1000 / 1, closed 1 m x 1 m box, a0 = 0.04 m, d = 0.025 m, two periods"
resolution: 0.025                  # d [m]
domain:                            # the box and its wall particles [m]
  min: [-0.15, -0.15]
  max: [1.15, 1.15]
fluids:
  - name: heavy                    # below
    density: 1000.0                # [kg/m^3]
    region: {expression: "y < 0.5 + 0.04*cos(pi*x)", bounds: {min: [0.0, 0.0], max: [1.0, 1.0]}}
  - name: light                    # above
    density: 1.0                   # [kg/m^3]
    region: {expression: "y >= 0.5 + 0.04*cos(pi*x)", bounds: {min: [0.0, 0.0], max: [1.0, 1.0]}}
walls:
  - box: {min: [0.0, 0.0], max: [1.0, 1.0]}
    sides: [left, right, bottom, top]
effects:
  gravity: {g: [0.0, -9.81]}       # [m/s^2]
interface:
  model: fip
solver:
  method: BICGSTAB
  preconditioner: muelu
  tolerance: 1.0e-10
time:
  end: 2.37                        # two periods at 1000:1 [s]
  courant: 0.1
output:
  every: 0.05                      # [s]
reference:
  type: interfacial_wave
