"""Model and dynamics bindings against the command line tool's `pemo dynamics` JSON and
against finite differences."""

import json

import numpy as np
import pytest

import pemo
from conftest import ROBOTS, run_pemo


def rel_close(a, b, tol):
    a, b = np.asarray(a), np.asarray(b)
    assert a.shape == b.shape
    assert np.all(np.abs(a - b) <= tol * np.maximum(1.0, np.abs(b))), np.max(np.abs(a - b))


def joint_args(names, values):
    return ",".join(f"{n}={v!r}" for n, v in zip(names, values))


@pytest.mark.parametrize("robot,options", [
    ("ur5_robot.urdf", {}),
    ("panda.urdf", {"locked": {"panda_finger_joint1": 0.01, "panda_finger_joint2": 0.02},
                    "gravity": [0.5, -1.0, -9.0]}),
    ("talos_left_arm.urdf", {}),
])
def test_dynamics_agree_with_pemo_dynamics(robot, options):
    path = ROBOTS / robot
    model = pemo.Model.from_urdf(str(path), **options)
    rng = np.random.default_rng(3)
    cli = []
    if "locked" in options:
        cli += ["--lock", joint_args(*zip(*options["locked"].items()))]
    if "gravity" in options:
        cli += ["--gravity", ",".join(repr(g) for g in options["gravity"])]
    for _ in range(3):
        q, qd, qdd = (rng.uniform(-1.5, 1.5, model.nq) for _ in range(3))
        names = model.joint_names
        ref = json.loads(run_pemo("dynamics", path, "--q", joint_args(names, q),
                                  "--qd", joint_args(names, qd), "--qdd",
                                  joint_args(names, qdd), *cli))
        assert ref["joints"] == names
        got = model.dynamics(q, qd, qdd)
        rel_close(got["tau"], [ref["tau"][n] for n in names], 1e-12)
        rel_close(got["wrench"], [ref["wrench"][n] for n in names], 1e-12)
        rel_close(got["mass_matrix"], ref["mass_matrix"], 1e-12)
        rel_close(model.torques(q, qd, qdd), got["tau"], 1e-12)
        rel_close(model.mass_matrix(q), got["mass_matrix"], 1e-12)


def test_model_properties():
    model = pemo.Model.from_urdf(str(ROBOTS / "ur5_robot.urdf"),
                                 active=["shoulder_lift_joint", "elbow_joint"],
                                 gravity=[0, 0, -3])
    assert model.joint_names == ["shoulder_lift_joint", "elbow_joint"]
    assert model.nq == 2
    np.testing.assert_array_equal(model.gravity, [0, 0, -3])
    assert set(model.locked) == {"shoulder_pan_joint", "wrist_1_joint", "wrist_2_joint",
                                 "wrist_3_joint"}
    np.testing.assert_array_equal(model.limits["effort"], [150.0, 150.0])
    np.testing.assert_array_equal(model.limits["upper"], [6.28318530718, 3.14159265359])  # URDF text


def test_derivatives_match_finite_differences():
    model = pemo.Model.from_urdf(str(ROBOTS / "ur5_robot.urdf"))
    rng = np.random.default_rng(7)
    x = [rng.uniform(-1, 1, model.nq) for _ in range(3)]
    d = model.derivatives(*x)
    rel_close(d["dtau_dqdd"], model.mass_matrix(x[0]), 1e-12)
    h = 1e-6
    for k, name in enumerate(("q", "qd", "qdd")):
        for c in range(model.nq):
            plus = [v.copy() for v in x]
            minus = [v.copy() for v in x]
            plus[k][c] += h
            minus[k][c] -= h
            fp, fm = model.dynamics(*plus), model.dynamics(*minus)
            fd_tau = (fp["tau"] - fm["tau"]) / (2 * h)
            fd_wrench = (fp["wrench"] - fm["wrench"]) / (2 * h)
            np.testing.assert_allclose(d["dtau_d" + name][:, c], fd_tau, rtol=1e-6, atol=1e-6)
            np.testing.assert_allclose(d["dwrench_d" + name][:, :, c], fd_wrench, rtol=1e-6,
                                       atol=1e-6)


def test_batches_equal_single_states():
    model = pemo.Model.from_urdf(str(ROBOTS / "panda.urdf"),
                                 locked={"panda_finger_joint1": 0, "panda_finger_joint2": 0})
    rng = np.random.default_rng(11)
    q, qd, qdd = (rng.uniform(-1, 1, (5, model.nq)) for _ in range(3))
    batch = model.dynamics_batch(q, qd, qdd)
    dbatch = model.derivatives_batch(q, qd, qdd)
    assert batch["wrench"].shape == (5, model.nq, 6)
    assert dbatch["dwrench_dq"].shape == (5, model.nq, 6, model.nq)
    for i in range(5):
        one = model.dynamics(q[i], qd[i], qdd[i])
        for key in one:
            np.testing.assert_array_equal(batch[key][i], one[key])
        done = model.derivatives(q[i], qd[i], qdd[i])
        for key in done:
            np.testing.assert_array_equal(dbatch[key][i], done[key])
    empty = model.dynamics_batch(np.zeros((0, model.nq)), np.zeros((0, model.nq)),
                                 np.zeros((0, model.nq)))
    assert empty["tau"].shape == (0, model.nq)
