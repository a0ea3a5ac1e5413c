# Merging of two rising bubbles (Grenier et al. 2013; docs/cases.md 3.3), written by
# experiments/rising_bubbles/make_scene.py --resolution 0.02 --radius 0.1 --spacing 0.25 --offset 0 --reynolds 35 --density-ratio 10 --end 0.4
# Liquid 1000 kg/m^3 with two bubbles of 100 kg/m^3 (ratio 10), radius 0.1 m,
# Re = 35 (mu_l = 8.0041 Pa s, bubbles mu_l / 10), no surface tension (Bo = inf),
# walls left, right and bottom, open top. No exact solution: the reference tracks the bubble
# centroids and the time they merge (app/references/bubble_tracker.hpp).
name: rising_bubbles_ci
description: "Two rising bubbles, 1000 / 100, R_b = 0.1 m, d = 0.02 m"
resolution: 0.02                  # d [m]
domain:
  min: [-0.08, -0.08]
  max: [0.88, 1.9]
fluids:
  - name: liquid
    density: 1000             # [kg/m^3]
    viscosity: 8.00408          # [Pa s]
    region: {difference: [{rectangle: {min: [0.0, 0.0], max: [0.8, 1.6]}}, {circle: {center: [0.4, 0.3], radius: 0.1}}, {circle: {center: [0.4, 0.55], radius: 0.1}}]}
  - name: bubbles
    density: 100             # [kg/m^3]
    viscosity: 0.800408          # [Pa s]
    region: {union: [{circle: {center: [0.4, 0.3], radius: 0.1}}, {circle: {center: [0.4, 0.55], radius: 0.1}}]}
walls:
  - box: {min: [0.0, 0.0], max: [0.8, 1.7]}
    sides: [left, right, bottom]
effects:
  gravity: {g: [0.0, -9.81]}     # [m/s^2]
  viscosity: {}
interface:
  model: fip
solver:
  method: BICGSTAB
  preconditioner: muelu
  tolerance: 1.0e-8
time:
  end: 0.4                   # [s]
  courant: 0.1
output:
  every: 0.05               # [s]
reference:
  type: bubbles
