"""Solves in threads run in parallel (pemo releases the GIL): a sweep over the final time of
the humanoid arm's joint-load problem with SLSQP.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/parallel_solves.py
"""

import pathlib
import time
from concurrent.futures import ThreadPoolExecutor

import pemo

ARM = pathlib.Path(__file__).resolve().parents[1] / "humanoid_arm"
final_times = [1.6, 1.8, 2.0, 2.2]
problems = [pemo.Problem.from_file(ARM / "joint_load.yaml",
                                   overrides={"trajectory.final_time": tf}) for tf in final_times]

start = time.perf_counter()
serial = [pemo.solve(p) for p in problems]
middle = time.perf_counter()
with ThreadPoolExecutor(max_workers=2) as pool:
    parallel = list(pool.map(pemo.solve, problems))
end = time.perf_counter()
for tf, r in zip(final_times, parallel):
    print(f"t_f = {tf} s: {r.status}, J = {r.objective:.6g}")
print(f"one after another {middle - start:.2f} s, two threads {end - middle:.2f} s")
