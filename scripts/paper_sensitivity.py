#!/usr/bin/env python3
"""How the paper's claims depend on the one calibrated unknown, the drives' rotor scale.

For each scale, the humanoid arm's URDF gets rotor inertias ASSUMED x scale (calibrate_arm.py)
in a scratch copy of examples/humanoid_arm/, and `pemo paper` solves the three tasks with both
backends from its fixed starts. Prints one Markdown table: per scale and claim, the verdict on
the best optimum and whether the claim holds on each backend's own best, and the time-optimal
t_f. docs/humanoid-arm.md shows its output.

  scripts/paper_sensitivity.py --pemo build/release/bin/pemo --scales 1,10,25,45.7
"""
import argparse
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import calibrate_arm  # noqa: E402

CLAIMS = ("time-optimal", "joint-load", "vertical-torque")


def paper(pemo, scale, work, starts):
    examples = pathlib.Path(work) / f"examples_{scale:g}"
    shutil.copytree(calibrate_arm.EXAMPLES, examples)
    calibrate_arm.write_urdf(examples / "humanoid_arm.urdf", scale)
    run = subprocess.run([pemo, "paper", "--examples", str(examples), "--starts", str(starts),
                          "--out", str(pathlib.Path(work) / f"paper_{scale:g}")],
                         capture_output=True, text=True)
    verdicts, holds, t_f = {}, {}, "?"
    claim = None
    for line in run.stderr.splitlines():
        m = re.match(r"(PASS|FAIL) ([a-z-]+):", line)
        if m:
            claim = m.group(2)
            verdicts[claim] = m.group(1)
            continue
        m = re.match(r"\s+(\w+): (holds|does not hold)", line)
        if m and claim:
            holds[(claim, m.group(1))] = "holds" if m.group(2) == "holds" else "no"
        m = re.match(r"paper: time_optimal with (\w+): best start \d+: \w+.*, t_f ([0-9.]+) s", line)
        if m:
            holds[("t_f", m.group(1))] = m.group(2)
    if not verdicts:
        sys.exit(f"paper_sensitivity: scale {scale}: pemo paper printed no verdicts "
                 f"(exit {run.returncode}):\n{run.stderr}")
    return verdicts, holds


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--pemo", default=str(calibrate_arm.ROOT / "build/release/bin/pemo"))
    p.add_argument("--scales", default="1,10,25,45.7")
    p.add_argument("--starts", type=int, default=8)
    a = p.parse_args()
    print("| rotor scale | t_f slsqp / ipopt [s] | claim | on the best optimum | slsqp's best | "
          "ipopt's best |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as work:
        for scale in (float(s) for s in a.scales.split(",")):
            verdicts, holds = paper(a.pemo, scale, work, a.starts)
            tf = f"{holds.get(('t_f', 'slsqp'), '?')} / {holds.get(('t_f', 'ipopt'), '?')}"
            for claim in CLAIMS:
                print(f"| {scale:g} | {tf} | {claim} | {verdicts.get(claim, '?')} | "
                      f"{holds.get((claim, 'slsqp'), '?')} | {holds.get((claim, 'ipopt'), '?')} |")
                tf = ""


if __name__ == "__main__":
    main()
