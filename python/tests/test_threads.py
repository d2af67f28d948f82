"""The GIL is released while pemo solves and runs dynamics batches: threads run in parallel."""

import hashlib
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


def wall(tasks):
    """Wall time of running the callables `tasks` each in its own thread [s]."""
    threads = [threading.Thread(target=t) for t in tasks]
    start = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return time.perf_counter() - start


def hash_ratio():
    """Wall time of two threads hashing against one: work that releases the GIL without pemo,
    so ~1 when the machine has two free cores, ~2 when other processes take them."""
    data = bytes(16_000_000)

    def work():
        hashlib.sha256(data).digest()

    return wall([work, work]) / wall([work])


@pytest.mark.skipif(cpus() < 2, reason="needs 2 CPUs to run two solves at once")
def test_two_threads_take_less_than_two_solves_in_a_row():
    p = problem()
    reference = pemo.solve(p)
    singles, pairs = [], []
    for _ in range(3):  # the fastest of three: other processes share the machine
        singles.append(wall([lambda: pemo.solve(p)]))
        results = []
        pairs.append(wall([lambda: results.append(pemo.solve(p))] * 2))
        for r in results:
            assert r.objective == reference.objective  # nothing shared between the solves
        if min(pairs) / min(singles) < 1.9:
            return
    hashed = min(hash_ratio() for _ in range(3))
    if hashed > 1.6:
        pytest.skip(f"no second core free: two threads of GIL-free hashing took {hashed:.2f}x "
                    f"one (two solves {min(pairs):.3f} s, one {min(singles):.3f} s)")
    pytest.fail(f"two solves in threads took {min(pairs):.3f} s, one {min(singles):.3f} s, "
                f"while two threads of hashing took {hashed:.2f}x one")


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
