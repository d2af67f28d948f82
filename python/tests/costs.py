"""Costs written in Python that mirror the compiled plugins (plugins/*), for the suite, the
docs' measurements and examples/python."""

import numpy as np


class JointLoad:
    """plugins/joint_load in Python: L = sum_i w_i W_i^2 + w_7 tau^2 of one joint (eq. 16)."""

    def __init__(self, joint, index, weights=None):
        self.wrench_joints = [joint]
        self.index = index
        w = np.ones(7) if weights is None else np.asarray(weights, dtype=float)
        self.w6, self.w7 = w[:6], w[6]
        self.calls = 0

    def running(self, sample):
        self.calls += 1
        wrench = sample.wrench[0]
        tau = sample.tau[self.index]
        grad_tau = np.zeros_like(sample.tau)
        grad_tau[self.index] = 2.0 * self.w7 * tau
        value = float(np.sum(self.w6 * wrench * wrench) + self.w7 * tau * tau)
        return value, {"wrench": (2.0 * self.w6 * wrench)[np.newaxis, :], "tau": grad_tau}


class FinalTime:
    """Time-optimal as a terminal cost Phi = t_f (the plugin integrates L = 1 instead)."""

    def running(self, sample):
        return 0.0

    def terminal(self, sample):
        return sample.t, {"t": 1.0}
