"""What calling pemo from Python costs: dynamics per state (one call each, and batches of
1000 states) and a Python cost against the compiled plugin of the same cost. Prints the
tables of docs/benchmarks.md and docs/python.md. Run pinned to one core, Release build:

    PYTHONPATH=build/release/python taskset -c 1 /usr/bin/python3 python/benchmarks/overhead.py
"""

import pathlib
import statistics
import sys
import timeit

import numpy as np

import pemo

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python" / "tests"))
from costs import JointLoad  # noqa: E402


def per_call(stmt, number, repeat=7):
    """Median over `repeat` runs of the time per call [s]."""
    return statistics.median(t / number for t in timeit.repeat(stmt, number=number, repeat=repeat))


def dynamics_table():
    model = pemo.Model.from_urdf(str(ROOT / "tests" / "data" / "robots" / "ur5_robot.urdf"))
    rng = np.random.default_rng(1)
    q, qd, qdd = (rng.uniform(-1, 1, model.nq) for _ in range(3))
    Q, Qd, Qdd = (rng.uniform(-1, 1, (1000, model.nq)) for _ in range(3))
    rows = [
        ("torques(q, qd, qdd), one state", per_call(lambda: model.torques(q, qd, qdd), 20000)),
        ("dynamics(..., mass_matrix=False), one state",
         per_call(lambda: model.dynamics(q, qd, qdd, mass_matrix=False), 20000)),
        ("dynamics_batch(..., mass_matrix=False), per state of 1000",
         per_call(lambda: model.dynamics_batch(Q, Qd, Qdd, mass_matrix=False), 50) / 1000),
        ("dynamics(q, qd, qdd), one state", per_call(lambda: model.dynamics(q, qd, qdd), 20000)),
        ("dynamics_batch(q, qd, qdd), per state of 1000",
         per_call(lambda: model.dynamics_batch(Q, Qd, Qdd), 50) / 1000),
        ("derivatives(q, qd, qdd), one state",
         per_call(lambda: model.derivatives(q, qd, qdd), 5000)),
        ("derivatives_batch(q, qd, qdd), per state of 1000",
         per_call(lambda: model.derivatives_batch(Q, Qd, Qdd), 10) / 1000),
    ]
    print("| ur5 (6 joints), through Python | time per state |")
    print("|---|---|")
    for label, seconds in rows:
        print(f"| `{label}` | {seconds * 1e6:.2f} µs |")


def cost_table(repeat=3):
    problem = pemo.Problem.from_file(ROOT / "examples" / "humanoid_arm" / "joint_load.yaml")
    compiled, python, calls = [], [], 0
    for _ in range(repeat):
        compiled.append(pemo.solve(problem))
        cost = JointLoad("shoulder_flexion", index=0)
        python.append(pemo.solve(problem, cost=cost))
        calls = cost.calls
    c_eval = statistics.median(r.evaluation_time for r in compiled)
    p_eval = statistics.median(r.evaluation_time for r in python)
    c_solve = statistics.median(r.solve_time for r in compiled)
    p_solve = statistics.median(r.solve_time for r in python)
    print("| joint_load.yaml, slsqp | solve | of which evaluations | J |")
    print("|---|---|---|---|")
    print(f"| compiled plugins/joint_load | {c_solve:.3f} s | {c_eval:.3f} s | "
          f"{compiled[0].objective:.10g} |")
    print(f"| Python JointLoad (python/tests/costs.py) | {p_solve:.3f} s | {p_eval:.3f} s | "
          f"{python[0].objective:.10g} |")
    print(f"\n{calls} calls of running() per solve, {compiled[0].iterations} iterations: "
          f"{(p_eval - c_eval) / calls * 1e6:.1f} µs more per call than the compiled plugin.")


if __name__ == "__main__":
    dynamics_table()
    print()
    cost_table()
