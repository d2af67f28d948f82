"""What calling pemo from Python costs: dynamics per state (one call each, and batches of
1000 states) and a Python cost against the compiled plugin of the same cost. Prints the
tables of docs/benchmarks.md and docs/python.md. Run pinned to one core, Release build:

    PYTHONPATH=build/release/python taskset -c 1 /usr/bin/python3 python/benchmarks/overhead.py
"""

import pathlib
import statistics
import sys
import time
import timeit

import numpy as np

import pemo

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python" / "tests"))
from costs import JointLoad  # noqa: E402


def per_call(stmt, number, repeat=7):
    """Median over `repeat` runs of the CPU time per call [s] (CPU time, as Google Benchmark's
    column: on a shared machine wall time mostly measures the other processes)."""
    times = timeit.repeat(stmt, number=number, repeat=repeat, timer=time.process_time)
    return statistics.median(t / number for t in times)


def solve_cpu(problem, **kwargs):
    """A solve and the process CPU time it took [s]."""
    start = time.process_time()
    result = pemo.solve(problem, **kwargs)
    return result, time.process_time() - start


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
        compiled.append(solve_cpu(problem))
        cost = JointLoad("shoulder_flexion", index=0)
        python.append(solve_cpu(problem, cost=cost))
        calls = cost.calls
    c_cpu = statistics.median(t for _, t in compiled)
    p_cpu = statistics.median(t for _, t in python)
    print("| joint_load.yaml, slsqp | solve, CPU time | J | iterations |")
    print("|---|---|---|---|")
    for label, runs, cpu in (("compiled plugins/joint_load", compiled, c_cpu),
                             ("Python JointLoad (python/tests/costs.py)", python, p_cpu)):
        print(f"| {label} | {cpu:.3f} s | {runs[0][0].objective:.10g} | "
              f"{runs[0][0].iterations} |")
    print(f"\n{calls} calls of running() per solve: {(p_cpu - c_cpu) / calls * 1e6:.1f} µs "
          f"more per call than the compiled plugin; the solve takes {p_cpu / c_cpu:.1f}x as long.")


if __name__ == "__main__":
    dynamics_table()
    print()
    cost_table()
