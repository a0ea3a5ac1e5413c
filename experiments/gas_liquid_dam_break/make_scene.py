#!/usr/bin/env python3
"""Writes a gas-liquid dam-break scene (docs/cases.md 3.4; Colagrossi & Landrini 2003 geometry at
prototype scale, the FIP paper's Fig. 4) from the column height H.

Water column 2H long and H high against the left wall of a tank 5.366 H long and 3 H high, the
rest of the tank air up to y = 3 H; walls left, right and bottom; the air's top is a free
surface (the open-top air layer: p = 0 there, so the PPE is not singular). Gas incompressible,
no surface tension, no viscosity (the FIP paper names none). Probe on the impact (right) wall at
y = 0.2 H.

    python3 make_scene.py --height 10 --resolution 0.25 --out scene.yaml      # paper: H = 10 m, d = H / 40
    python3 make_scene.py --height 10 --resolution 1.0 --end 3 --out ci.yaml   # the CI size
"""
import argparse
import math


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--height", type=float, default=10.0, help="column height H [m]")
    ap.add_argument("--resolution", type=float, default=0.25, help="particle spacing d [m]")
    ap.add_argument("--gas-density", type=float, default=1.0, help="[kg/m^3]")
    ap.add_argument("--liquid-density", type=float, default=1000.0, help="[kg/m^3]")
    ap.add_argument("--end", type=float, default=10.0, help="end time [s]")
    ap.add_argument("--every", type=float, default=0.1, help="frame interval [s]")
    ap.add_argument("--model", default="fip", help="interface.model")
    ap.add_argument("--name", default="gas_liquid_dam_break")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    for name in ("height", "resolution", "gas_density", "liquid_density", "end"):
        if not (getattr(a, name) > 0 and math.isfinite(getattr(a, name))):
            raise SystemExit(f"--{name.replace('_', '-')} {getattr(a, name)}: must be a finite number > 0")
    if not a.gas_density < a.liquid_density:
        raise SystemExit(f"--gas-density {a.gas_density}: must be below --liquid-density {a.liquid_density}")
    if not a.every >= 0:
        raise SystemExit(f"--every {a.every}: must be >= 0 [s]")
    H, d = a.height, a.resolution
    if H / d < 4:
        raise SystemExit(f"--resolution {d} m: fewer than 4 particles over H = {H} m")
    # the wall lattice needs whole numbers of spacings: 5.366 H rounded to them
    L, T = round(5.366 * H / d) * d, round(3.0 * H / d) * d
    text = f"""# Gas-liquid dam break (docs/cases.md 3.4; Colagrossi & Landrini 2003 geometry at prototype
# scale, the FIP paper's Fig. 4), written by experiments/gas_liquid_dam_break/make_scene.py
#   --height {H:g} --resolution {d:g} --end {a.end:g}
# Water column 2H x H = {2 * H:g} m x {H:g} m in a tank {L:.6g} m x {T:g} m (5.366 H and 3 H
# rounded to whole spacings), air ({a.gas_density:g} kg/m^3)
# everywhere else up to y = 3H, walls left, right and bottom, open top (the air's top is a
# free surface). Gas incompressible, no surface tension, no viscosity. Probe on the impact wall
# at y = 0.2 H. No published data: the reference tracks the water front and the time it
# reaches the far wall; --set interface.model=single_phase drops the air (the FIP paper's top row).
name: {a.name}
description: "Gas-liquid dam break, H = {H:g} m, d = {d:g} m, {a.liquid_density:g} / {a.gas_density:g}"
resolution: {d:g}                  # d [m]
domain:
  min: [{-4 * d:.6g}, {-4 * d:.6g}]
  max: [{L + 4 * d:.6g}, {T + H:.6g}]
fluids:
  - name: water
    density: {a.liquid_density:g}  # [kg/m^3]
    region: {{rectangle: {{min: [0.0, 0.0], max: [{2 * H:.6g}, {H:.6g}]}}}}
  - name: air
    density: {a.gas_density:g}     # [kg/m^3]
    region: {{difference: [{{rectangle: {{min: [0.0, 0.0], max: [{L:.6g}, {T:.6g}]}}}}, {{rectangle: {{min: [0.0, 0.0], max: [{2 * H:.6g}, {H:.6g}]}}}}]}}
walls:
  - box: {{min: [0.0, 0.0], max: [{L:.6g}, {T + 0.5 * H:.6g}]}}
    sides: [left, right, bottom]
effects:
  gravity: {{g: [0.0, -9.81]}}     # [m/s^2]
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
  type: liquid_front
  column_width: {2 * H:g}          # the column's length 2H [m]: front_Z = x_front / 2H
  probe: [{L:.6g}, {0.2 * H:.6g}]  # impact wall, y = 0.2 H [m]
"""
    with open(a.out, "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
