"""Time-optimal point-to-point motion of a UR5, the problem written as a Python dict, the
result plotted with matplotlib (Agg, no display needed).

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/ur5_time_optimal.py [OUT]

writes OUT/ur5_time_optimal.png (default: out/python/) and prints the outcome.
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import pemo  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
URDF = ROOT / "tests" / "data" / "robots" / "ur5_robot.urdf"

problem = {
    "name": "ur5_time_optimal",
    "model": {"urdf": str(URDF)},
    "trajectory": {"samples": 60, "final_time": {"free": True, "initial": 3.0}},
    "start": {"shoulder_pan_joint": 0, "shoulder_lift_joint": "-pi/2", "elbow_joint": "pi/2",
              "wrist_1_joint": 0, "wrist_2_joint": 0, "wrist_3_joint": 0},
    "goal": {"shoulder_pan_joint": "pi/2", "shoulder_lift_joint": "-pi/4", "elbow_joint": 0,
             "wrist_1_joint": "pi/4", "wrist_2_joint": "pi/2", "wrist_3_joint": 0},
    "cost": {"plugin": "time_optimal"},
    "solver": {"backend": "slsqp"},
}


def main(out_dir):
    result = pemo.solve(problem)
    print(f"{result.status}: t_f = {result.final_time:.4f} s, {result.iterations} iterations, "
          f"{result.solve_time:.2f} s, worst violation {result.max_violation:.2g}")
    limits = result.summary["limits"]
    t = np.linspace(0.0, result.final_time, 400)
    s = result.trajectory.evaluate(t)
    joints = result.trajectory.joint_names

    fig, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    for j, name in enumerate(joints):
        axes[0].plot(t, s["q"][:, j], label=name)
        axes[1].plot(t, s["qd"][:, j] / limits["velocity"][j])
        axes[2].plot(t, s["tau"][:, j] / limits["torque"][j])
    axes[0].set_ylabel("q [rad]")
    axes[1].set_ylabel("q̇ / q̇_max")
    axes[2].set_ylabel("τ / τ_max")
    axes[2].set_xlabel("t [s]")
    for ax in axes[1:]:
        ax.axhline(1.0, color="k", lw=0.5)
        ax.axhline(-1.0, color="k", lw=0.5)
    axes[0].legend(fontsize=7, ncol=2)
    axes[0].set_title(f"UR5 time-optimal, t_f = {result.final_time:.3f} s")
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    fig.savefig(out / "ur5_time_optimal.png", dpi=100)
    print(f"wrote {out / 'ur5_time_optimal.png'}")
    return result


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/python")
