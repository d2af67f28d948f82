"""Solves in threads run in parallel (pemo releases the GIL): a sweep over the final time of
the humanoid arm's joint-load problem with SLSQP, one after another and in two threads. Two
threads of GIL-free hashing against one show whether the machine had a second core free.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/parallel_solves.py
"""

import hashlib
import pathlib
import time
from concurrent.futures import ThreadPoolExecutor

import pemo

ARM = pathlib.Path(__file__).resolve().parents[1] / "humanoid_arm"
final_times = [1.6, 1.8, 2.0, 2.2]
problems = [pemo.Problem.from_file(ARM / "joint_load.yaml",
                                   overrides={"trajectory.final_time": tf}) for tf in final_times]


def timed(function, items):
    start = time.perf_counter()
    out = function(items)
    return out, time.perf_counter() - start


def in_threads(function):
    def run(items):
        with ThreadPoolExecutor(max_workers=2) as pool:
            return list(pool.map(function, items))
    return run


serial, serial_time = timed(lambda ps: [pemo.solve(p) for p in ps], problems)
parallel, parallel_time = timed(in_threads(pemo.solve), problems)
for tf, r in zip(final_times, parallel):
    print(f"t_f = {tf} s: {r.status}, J = {r.objective:.6g}")
data = [bytes(16_000_000)] * 4
_, hash_serial = timed(lambda ds: [hashlib.sha256(d).digest() for d in ds], data)
_, hash_parallel = timed(in_threads(lambda d: hashlib.sha256(d).digest()), data)
print(f"solves: one after another {serial_time:.2f} s, two threads {parallel_time:.2f} s "
      f"(speed-up {serial_time / parallel_time:.2f}); hashing, the machine's own: "
      f"{hash_serial / hash_parallel:.2f}")
