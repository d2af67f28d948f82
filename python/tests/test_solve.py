"""pemo.solve against `pemo solve` on the examples; problems from files and dicts; results,
summaries and trajectories."""

import csv

import numpy as np
import pytest

import pemo
from conftest import ARM, ROBOTS, cli_solve


@pytest.mark.parametrize("name,backend", [("time_optimal", "slsqp"), ("joint_load", "slsqp"),
                                          ("time_optimal", "ipopt")])
def test_same_optimum_as_pemo_solve(tmp_path, name, backend):
    problem = ARM / f"{name}.yaml"
    ref = cli_solve(problem, tmp_path, "--solver", backend)
    result = pemo.solve(pemo.Problem.from_file(problem), backend=backend)
    assert result.success and ref["success"]
    assert result.status == ref["status"] == "solved"
    assert result.objective == pytest.approx(ref["objective"], rel=1e-12)
    assert result.final_time == pytest.approx(ref["final_time"], rel=1e-12)
    assert result.iterations == ref["iterations"]
    for joint, coefficients in ref["spline"]["coefficients"].items():
        np.testing.assert_allclose(result.summary["spline"]["coefficients"][joint], coefficients,
                                   rtol=1e-12, atol=1e-12)
    # The summary is summary.json's builder: the same keys, the same problem data, less what
    # only a written result has (its run id, the CSV's size, the figures).
    written = ("run_id", "trajectory_csv", "figures")
    assert list(result.summary) == [key for key in ref if key not in written]
    for key in ("problem", "solver", "joints", "limits", "start", "goal", "cost", "urdf"):
        assert result.summary[key] == ref[key]


def test_starts_keep_the_best_certified_start():
    one = pemo.solve(ARM / "vertical_torque.yaml", backend="ipopt")
    many = pemo.solve(ARM / "vertical_torque.yaml", backend="ipopt", starts=3)
    starts = many.summary["starts"]
    assert [s["index"] for s in starts] == [0, 1, 2]
    assert starts[0]["objective"] == one.objective
    assert many.success
    assert many.objective == min(s["objective"] for s in starts if s["success"])
    assert many.summary["best_start"] == [s["objective"] for s in starts].index(many.objective)


def arm_time_optimal():
    return {
        "name": "time_optimal",
        "model": {"urdf": "humanoid_arm.urdf"},
        "trajectory": {"degree": 4, "control_points": 20, "samples": 100,
                       "final_time": {"free": True, "initial": 2.0, "min": 0.05, "max": 10.0}},
        "start": {"shoulder_flexion": "-pi/4", "shoulder_abduction": 0, "elbow": 0},
        "goal": {"shoulder_flexion": np.pi / 4, "shoulder_abduction": 0.0, "elbow": "pi/4"},
        "cost": {"plugin": "time_optimal"},
        "solver": {"backend": "slsqp"},
    }


def test_dict_and_file_give_the_same_solution():
    from_file = pemo.solve(ARM / "time_optimal.yaml")
    problem = pemo.Problem.from_dict(arm_time_optimal(), base_dir=ARM)
    assert problem.joint_names == ["shoulder_flexion", "shoulder_abduction", "elbow"]
    np.testing.assert_allclose(problem.start, [-np.pi / 4, 0, 0], rtol=0, atol=1e-15)
    assert problem.cost == "time_optimal" and problem.backend == "slsqp"
    from_dict = pemo.solve(problem)
    assert from_dict.final_time == from_file.final_time
    np.testing.assert_array_equal(from_dict.trajectory.coefficients,
                                  from_file.trajectory.coefficients)


def test_result_fields_and_trajectory_agree_with_the_csv(tmp_path):
    ref = cli_solve(ARM / "joint_load.yaml", tmp_path)
    result = pemo.solve(ARM / "joint_load.yaml")
    s = result.summary
    assert s["objective"] == result.objective and s["final_time"] == result.final_time
    assert s["success"] == result.success and s["iterations"] == result.iterations
    assert result.verified and result.solver_success and result.max_violation == 0.0
    assert result.solve_time > 0 and 0 < result.evaluation_time <= result.solve_time
    assert result.rounds == ref["rounds"] and result.evaluations == ref["evaluations"]

    with open(tmp_path / "trajectory.csv") as f:
        rows = list(csv.reader(f))
    header, values = rows[0], np.array(rows[1:], dtype=float)
    t = values[:, 0]
    got = result.trajectory.evaluate(t)
    joints = result.trajectory.joint_names
    for kind in ("q", "qd", "qdd", "tau"):
        for j, joint in enumerate(joints):
            col = header.index(f"{kind}.{joint}")
            np.testing.assert_allclose(got[kind][:, j], values[:, col], rtol=1e-12, atol=1e-9)
    for j, joint in enumerate(joints):
        for r, axis in enumerate(("fx", "fy", "fz", "mx", "my", "mz")):
            col = header.index(f"wrench.{joint}.{axis}")
            np.testing.assert_allclose(got["wrench"][:, j, r], values[:, col], rtol=1e-12,
                                       atol=1e-9)
    np.testing.assert_array_equal(result.trajectory.q(t), got["q"])
    np.testing.assert_array_equal(result.trajectory.tau(0.5),
                                  result.trajectory.tau(np.array([0.5]))[0])
    assert result.trajectory.wrench(0.5).shape == (3, 6)
    assert result.trajectory.q(0.0).shape == (3,)
    np.testing.assert_allclose(result.trajectory.q(0.0), result.summary["start"], atol=1e-15)
    np.testing.assert_allclose(result.initial_guess.q(result.initial_guess.final_time),
                               result.summary["goal"], atol=1e-12)


def test_options_reach_the_backend():
    capped = pemo.solve(ARM / "time_optimal.yaml", options={"max_iterations": 3},
                        )
    assert capped.status == "iteration_limit" and not capped.success
    # A file's overrides work like `pemo solve --set`.
    problem = pemo.Problem.from_file(ARM / "time_optimal.yaml",
                                     overrides={"trajectory.samples": 30})
    assert pemo.solve(problem).summary["samples"] == 30


def test_plugins_and_backends():
    found = {p["name"]: p for p in pemo.plugins()}
    for name in ("time_optimal", "joint_load", "vertical_torque"):
        assert found[name]["ok"], found.get(name)
    backends = pemo.backends()
    assert {"slsqp", "ipopt"} <= set(backends)
    ipopt_options = {o["name"] for o in backends["ipopt"]["options"]}
    assert "ipopt.mu_strategy" in ipopt_options
    assert backends["ipopt"]["equalities"]


def test_ur5_problem_from_a_dict():
    model = pemo.Model.from_urdf(str(ROBOTS / "ur5_robot.urdf"))
    problem = pemo.Problem.from_dict({
        "model": {"urdf": str(ROBOTS / "ur5_robot.urdf")},
        "trajectory": {"samples": 30, "final_time": {"free": True, "initial": 3.0}},
        "start": np.zeros(model.nq),
        "goal": [1.0, -1.0, 1.0, 0.5, 0.5, 0.5],
        "cost": {"plugin": "time_optimal"},
    })
    result = pemo.solve(problem)
    assert result.success, result.message
    # Verified on the dense grid: 10 points per sample interval.
    grid = np.linspace(0, result.final_time, 10 * (30 - 1) + 1)
    peak = np.max(np.abs(result.trajectory.tau(grid)) / model.limits["effort"])
    assert peak <= 1.0 + 1e-6
