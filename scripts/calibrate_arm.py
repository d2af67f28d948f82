#!/usr/bin/env python3
"""Calibrates the paper's arm (DESIGN: the paper's t_f = 0.83 s calibrates one unknown).

The paper publishes one number that depends on its arm's inertia: the time-optimal motion
takes 0.83 s. The links keep their assumed masses (docs/humanoid-arm.md); the three drives'
rotor inertias get one common scale factor s, found here by bisection on log s so that pemo's
time-optimal final time is the target. Each step runs `pemo solve` on the time-optimal problem
with the rotor inertias given as `model.actuators` overrides, so the URDF is only read.

  scripts/calibrate_arm.py --pemo build/release/bin/pemo            # find s, print the table
  scripts/calibrate_arm.py --pemo build/release/bin/pemo --write    # ... and write it into the URDF
  scripts/calibrate_arm.py --pemo build/release/bin/pemo --table 1,10,25,45.7   # t_f per scale

The assumed rotor inertias (scale 1) are ASSUMED below; gear ratios stay the URDF's 100.
"""
import argparse
import json
import math
import pathlib
import re
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples" / "humanoid_arm"
# Axial rotor inertias [kg m^2] of the drives as first assumed (docs/humanoid-arm.md): small
# motors behind gear ratio 100. Scale 1 means these.
ASSUMED = {"shoulder_flexion": 1.0e-4, "shoulder_abduction": 1.2e-4, "elbow": 3.0e-5}
GEAR_RATIO = 100.0


def actuator_sets(scale):
    sets = []
    for joint, inertia in ASSUMED.items():
        sets += ["--set", f"model.actuators.{joint}.rotor_inertia={inertia * scale!r}",
                 "--set", f"model.actuators.{joint}.gear_ratio={GEAR_RATIO!r}"]
    return sets


def time_optimal(pemo, scale, backend, work):
    """pemo's certified time-optimal t_f [s] of the arm with rotor inertias x scale."""
    out = pathlib.Path(work) / f"{backend}_{scale!r}"
    cmd = [pemo, "-q", "solve", str(EXAMPLES / "time_optimal.yaml"), "--solver", backend,
           "--out", str(out)] + actuator_sets(scale)
    run = subprocess.run(cmd, capture_output=True, text=True)
    summary = out / "summary.json"
    if not summary.exists():
        sys.exit(f"calibrate_arm: {' '.join(cmd)} failed (exit {run.returncode}): {run.stderr}")
    s = json.loads(summary.read_text())
    if not s["success"]:
        sys.exit(f"calibrate_arm: scale {scale}: {backend} did not solve ({s['status']}): "
                 f"{s['message']}")
    return s["final_time"]


def calibrate(pemo, target, backend, work, lo=1.0, hi=200.0, steps=30):
    """Bisection on log s: t_f grows with the rotor inertia (a heavier arm is slower)."""
    t_lo, t_hi = time_optimal(pemo, lo, backend, work), time_optimal(pemo, hi, backend, work)
    if not t_lo < target < t_hi:
        sys.exit(f"calibrate_arm: target {target} s outside [{t_lo}, {t_hi}] s for scales "
                 f"[{lo}, {hi}]")
    for _ in range(steps):
        mid = math.sqrt(lo * hi)
        t = time_optimal(pemo, mid, backend, work)
        print(f"  scale {mid:10.5g}: t_f {t:.5f} s", file=sys.stderr)
        if abs(t - target) <= 1e-4 * target:
            return mid
        lo, hi = (mid, hi) if t < target else (lo, mid)
    return math.sqrt(lo * hi)


def write_urdf(path, scale):
    """Sets every assumed drive's <drake:rotor_inertia> to ASSUMED x scale, in place."""
    text = path.read_text()
    for joint, inertia in ASSUMED.items():
        block = re.compile(r'(<transmission name="' + joint +
                           r'_transmission">.*?<drake:rotor_inertia value=")[^"]*(")', re.S)
        text, n = block.subn(lambda m: m.group(1) + f"{inertia * scale:.6g}" + m.group(2), text)
        if n != 1:
            sys.exit(f"calibrate_arm: {path}: no rotor inertia of {joint} to write")
    text, n = re.subn(r"rotor scale [0-9.eE+-]+", f"rotor scale {scale:.3g}", text)
    if n != 1:
        sys.exit(f"calibrate_arm: {path}: no 'rotor scale' note to update")
    path.write_text(text)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--pemo", default=str(ROOT / "build/release/bin/pemo"))
    p.add_argument("--target", type=float, default=0.83, help="time-optimal t_f [s]")
    p.add_argument("--backend", default="ipopt", help="backend of the bisection")
    p.add_argument("--table", help="comma-separated scales: print t_f per scale and backend, only")
    p.add_argument("--write", action="store_true",
                   help="write the scale (3 significant digits) into examples/humanoid_arm's URDF")
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as work:
        if a.table:
            scales = [float(s) for s in a.table.split(",")]
        else:
            found = calibrate(a.pemo, a.target, a.backend, work)
            scale = float(f"{found:.3g}")
            print(f"scale {found:.6g} -> {scale} (3 significant digits)")
            scales = [scale]
        print("| rotor scale | t_f slsqp [s] | t_f ipopt [s] |")
        print("|---|---|---|")
        for s in scales:
            print(f"| {s:g} | {time_optimal(a.pemo, s, 'slsqp', work):.4f} | "
                  f"{time_optimal(a.pemo, s, 'ipopt', work):.4f} |")
        if a.write and not a.table:
            write_urdf(EXAMPLES / "humanoid_arm.urdf", scale)
            print(f"wrote rotor scale {scale:g} into {EXAMPLES / 'humanoid_arm.urdf'}")


if __name__ == "__main__":
    main()
