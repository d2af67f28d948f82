"""A cost written in Python, used like a plugin: the paper's joint load (eq. 16) on the
humanoid arm, solved with the Python cost and with the compiled plugins/joint_load.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/python_cost.py
"""

import pathlib

import numpy as np

import pemo

ARM = pathlib.Path(__file__).resolve().parents[1] / "humanoid_arm"


class JointLoad:
    """L = W·W + τ² of one joint: the value and its partials with respect to the sample."""

    def __init__(self, joint, index):
        self.wrench_joints = [joint]  # the wrenches this cost reads, rows of sample.wrench
        self.index = index

    def running(self, sample):
        w = sample.wrench[0]  # (fx, fy, fz, mx, my, mz) of the joint [N, N m]
        tau = sample.tau[self.index]
        grad_tau = np.zeros_like(sample.tau)
        grad_tau[self.index] = 2.0 * tau
        return float(w @ w + tau * tau), {"wrench": 2.0 * w[np.newaxis, :], "tau": grad_tau}


problem = pemo.Problem.from_file(ARM / "joint_load.yaml")
compiled = pemo.solve(problem)
python = pemo.solve(problem, cost=JointLoad("shoulder_flexion", 0))
for label, r in (("plugin", compiled), ("python", python)):
    print(f"{label}: {r.status}, J = {r.objective:.10g} N^2 s, {r.solve_time:.2f} s "
          f"({r.evaluation_time:.2f} s in evaluations)")
