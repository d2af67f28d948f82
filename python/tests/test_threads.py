"""The GIL is released while pemo solves and runs dynamics batches, and threads share nothing.
The speed-up of solves in threads is measured by examples/python/parallel_solves.py, not here:
a timing on a shared machine is a benchmark, not a test."""

import threading
import time

import numpy as np

import pemo
from conftest import ARM, ROBOTS


def problem():
    # SLSQP (Ipopt serializes itself); CPU-bound, a few hundred ms per solve (joint_load takes
    # ten since SLSQP is preconditioned: too short to see the main thread run beside it).
    return pemo.Problem.from_file(ARM / "time_optimal.yaml")


def test_main_thread_runs_while_a_solve_runs():
    """With the GIL held, the main thread would stall for the whole solve."""
    p = problem()
    results = []
    worker = threading.Thread(target=lambda: results.append(pemo.solve(p)))
    ticks, last, longest = 0, None, 0.0
    worker.start()
    while worker.is_alive():
        now = time.perf_counter()
        if last is not None:
            longest = max(longest, now - last)
        last = now
        ticks += 1
        time.sleep(0.001)
    worker.join()
    solve_time = results[0].solve_time
    assert solve_time > 0.05
    assert ticks > 10
    assert longest < 0.5 * solve_time, (longest, solve_time)


def test_solves_of_one_problem_in_threads_share_nothing():
    p = problem()
    reference = pemo.solve(p)
    results = []
    threads = [threading.Thread(target=lambda: results.append(pemo.solve(p))) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(results) == 2
    for r in results:
        assert r.objective == reference.objective


def test_dynamics_batches_in_threads_agree():
    model = pemo.Model.from_urdf(str(ROBOTS / "ur5_robot.urdf"))
    rng = np.random.default_rng(5)
    states = [rng.uniform(-1, 1, (2000, model.nq)) for _ in range(3)]
    expected = model.dynamics_batch(*states)["tau"]
    out = [None] * 4

    def run(i):
        out[i] = model.dynamics_batch(*states)["tau"]

    threads = [threading.Thread(target=run, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for o in out:
        np.testing.assert_array_equal(o, expected)
