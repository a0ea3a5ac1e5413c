#!/usr/bin/env python3
"""Writes a merging-rising-bubbles scene (docs/cases.md 3.3) from its physical parameters.

Two bubbles of radius R_b in a liquid box with walls and an open top; the lower bubble at
(x0, y0), the upper one `spacing` centre-to-centre away at `offset` degrees from the vertical.
Viscosities from the Reynolds number Re = rho_l sqrt(g 2 R_b) 2 R_b / mu_l, the bubbles' a
tenth of the liquid's (docs/cases.md's proposal; the FIP paper says "consistent with [Grenier 2013]").

    python3 make_scene.py --resolution 0.005 --out scene.yaml          # paper resolution
    python3 make_scene.py --resolution 0.02 --end 0.4 --out ci.yaml    # the CI size
"""
import argparse
import math


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--resolution", type=float, default=0.005, help="particle spacing d [m]")
    ap.add_argument("--radius", type=float, default=0.1, help="bubble radius R_b [m]")
    ap.add_argument("--spacing", type=float, default=0.25, help="centre-to-centre distance [m]")
    ap.add_argument("--offset", type=float, default=0.0, help="angle of the upper bubble from the vertical [deg]")
    ap.add_argument("--reynolds", type=float, default=35.0, help="Re = rho_l sqrt(g 2R) 2R / mu_l")
    ap.add_argument("--density-ratio", type=float, default=10.0, help="rho_liquid / rho_bubble")
    ap.add_argument("--liquid-density", type=float, default=1000.0, help="[kg/m^3]")
    ap.add_argument("--width", type=float, default=0.8, help="box width [m]")
    ap.add_argument("--height", type=float, default=1.6, help="liquid depth [m]")
    ap.add_argument("--lower", type=float, nargs=2, default=[0.4, 0.3], help="lower bubble centre [m]")
    ap.add_argument("--end", type=float, default=1.0, help="end time [s]")
    ap.add_argument("--every", type=float, default=0.02, help="frame interval [s]")
    ap.add_argument("--model", default="fip", help="interface.model")
    ap.add_argument("--name", default="rising_bubbles")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    # every physical parameter must be positive (a density ratio above 1: the bubbles are light)
    for name in ("resolution", "radius", "spacing", "reynolds", "liquid_density", "width", "height", "end"):
        if not (getattr(a, name) > 0 and math.isfinite(getattr(a, name))):
            raise SystemExit(f"--{name.replace('_', '-')} {getattr(a, name)}: must be a finite number > 0")
    if not a.density_ratio > 1:
        raise SystemExit(f"--density-ratio {a.density_ratio}: must be > 1 (rho_liquid / rho_bubble)")
    if not a.every >= 0:
        raise SystemExit(f"--every {a.every}: must be >= 0 [s]")
    if a.radius < 4 * a.resolution:
        raise SystemExit(f"--radius {a.radius} m: fewer than 4 particles across a bubble radius at d = {a.resolution} m")

    g = 9.81
    R, d = a.radius, a.resolution
    rho_l = a.liquid_density
    rho_b = rho_l / a.density_ratio
    mu_l = rho_l * math.sqrt(g * 2 * R) * 2 * R / a.reynolds
    mu_b = mu_l / 10.0
    x0, y0 = a.lower
    th = math.radians(a.offset)
    x1, y1 = x0 + a.spacing * math.sin(th), y0 + a.spacing * math.cos(th)
    for (cx, cy) in [(x0, y0), (x1, y1)]:
        if cx - R < 2 * d or cx + R > a.width - 2 * d or cy - R < 2 * d or cy + R > a.height - 2 * d:
            raise SystemExit(f"bubble at ({cx:.3f}, {cy:.3f}) m with radius {R} m does not fit the "
                             f"{a.width} x {a.height} m box with 2 d of liquid around it")
    if a.spacing < 2 * R + d:
        raise SystemExit(f"--spacing {a.spacing} m: bubbles of radius {R} m overlap; need >= {2 * R + d:.4f} m")
    circle = lambda cx, cy: f"{{circle: {{center: [{cx:.6g}, {cy:.6g}], radius: {R:.6g}}}}}"
    bubbles = f"{{union: [{circle(x0, y0)}, {circle(x1, y1)}]}}"
    box = f"{{rectangle: {{min: [0.0, 0.0], max: [{a.width:.6g}, {a.height:.6g}]}}}}"
    text = f"""# Merging of two rising bubbles (Grenier et al. 2013; docs/cases.md 3.3), written by
# experiments/rising_bubbles/make_scene.py {'--resolution %g --radius %g --spacing %g --offset %g --reynolds %g --density-ratio %g --end %g' % (d, R, a.spacing, a.offset, a.reynolds, a.density_ratio, a.end)}
# Liquid {rho_l:g} kg/m^3 with two bubbles of {rho_b:g} kg/m^3 (ratio {a.density_ratio:g}), radius {R:g} m,
# Re = {a.reynolds:g} (mu_l = {mu_l:.5g} Pa s, bubbles mu_l / 10), no surface tension (Bo = inf),
# walls left, right and bottom, open top. No exact solution: the reference tracks the bubble
# centroids and the time they merge (app/references/bubble_tracker.hpp).
name: {a.name}
description: "Two rising bubbles, {rho_l:g} / {rho_b:g}, R_b = {R:g} m, d = {d:g} m"
resolution: {d:g}                  # d [m]
domain:
  min: [{-4 * d:.6g}, {-4 * d:.6g}]
  max: [{a.width + 4 * d:.6g}, {a.height + 0.3:.6g}]
fluids:
  - name: liquid
    density: {rho_l:g}             # [kg/m^3]
    viscosity: {mu_l:.6g}          # [Pa s]
    region: {{difference: [{box}, {circle(x0, y0)}, {circle(x1, y1)}]}}
  - name: bubbles
    density: {rho_b:g}             # [kg/m^3]
    viscosity: {mu_b:.6g}          # [Pa s]
    region: {bubbles}
walls:
  - box: {{min: [0.0, 0.0], max: [{a.width:.6g}, {a.height + 0.1:.6g}]}}
    sides: [left, right, bottom]
effects:
  gravity: {{g: [0.0, -9.81]}}     # [m/s^2]
  viscosity: {{}}
interface:
  model: {a.model}
solver:
  method: BICGSTAB
  preconditioner: muelu
  tolerance: 1.0e-8
time:
  end: {a.end:g}                   # [s]
  courant: 0.1
output:
  every: {a.every:g}               # [s]
reference:
  type: bubbles
"""
    with open(a.out, "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
