"""The GIL is released while pemo solves and runs dynamics batches: threads run in parallel."""

import os
import threading
import time

import numpy as np
import pytest

import pemo
from conftest import ARM, ROBOTS


def cpus():
    return len(os.sched_getaffinity(0))


def problem():
    # SLSQP (Ipopt serializes itself); CPU-bound, a few hundred ms per solve.
    return pemo.Problem.from_file(ARM / "joint_load.yaml")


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


@pytest.mark.skipif(cpus() < 2, reason="needs 2 CPUs to run two solves at once")
def test_two_threads_take_less_than_two_solves_in_a_row():
    p = problem()
    ratios = []
    for _ in range(3):  # the best of three trials: other processes share the machine
        start = time.perf_counter()
        one = pemo.solve(p)
        single = time.perf_counter() - start
        results = [None, None]

        def run(i):
            results[i] = pemo.solve(p)

        threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
        start = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        both = time.perf_counter() - start
        for r in results:
            assert r.objective == one.objective  # nothing shared between the solves
        ratios.append(both / single)
    assert min(ratios) < 1.9, ratios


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
