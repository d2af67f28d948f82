"""pemo's errors as Python exceptions with pemo's messages, and no crash on bad input."""

import math
import re

import numpy as np
import pytest

import pemo
from conftest import ARM, ROBOTS, cli_error


def test_exception_hierarchy():
    for cls in (pemo.InputError, pemo.ModelError, pemo.PluginError, pemo.SolverError):
        assert issubclass(cls, pemo.Error)
    assert issubclass(pemo.Error, Exception)


def test_missing_urdf_is_input_error():
    with pytest.raises(pemo.InputError, match="no-such.urdf"):
        pemo.Model.from_urdf("/nonexistent/no-such.urdf")


def test_broken_urdf_is_model_error_with_the_cli_message(tmp_path):
    bad = tmp_path / "bad.urdf"
    bad.write_text('<robot name="r"><link name="a"/><link name="b"/>'
                   '<joint name="j" type="revolute"><parent link="a"/><child link="b"/>'
                   '<axis xyz="0 0 1"/><limit lower="1" upper="-1" effort="1" velocity="1"/>'
                   '</joint></robot>')
    with pytest.raises(pemo.ModelError) as info:
        pemo.Model.from_urdf(str(bad))
    assert "lower" in str(info.value)
    assert str(info.value) in cli_error("inspect", bad)


def test_unknown_joint_in_active_list():
    with pytest.raises(pemo.InputError, match="nope"):
        pemo.Model.from_urdf(str(ROBOTS / "ur5_robot.urdf"), active=["nope"])


@pytest.fixture(scope="module")
def ur5():
    return pemo.Model.from_urdf(str(ROBOTS / "ur5_robot.urdf"))


def test_wrong_sizes_nan_and_types(ur5):
    z = np.zeros(6)
    with pytest.raises(pemo.InputError, match=r"q: expected an array of shape \(6,\), got \(5,\)"):
        ur5.dynamics(np.zeros(5), z, z)
    with pytest.raises(pemo.InputError, match=r"qd: expected an array of shape \(6,\)"):
        ur5.dynamics(z, np.zeros((6, 1)), z)
    with pytest.raises(pemo.InputError, match="qdd: entry 2 .* not a finite number"):
        ur5.torques(z, z, [0, 0, math.nan, 0, 0, 0])
    with pytest.raises(pemo.InputError, match="not a finite number"):
        ur5.mass_matrix([0, 0, 0, math.inf, 0, 0])
    with pytest.raises(TypeError):
        ur5.dynamics("abc", z, z)
    with pytest.raises(pemo.InputError, match=r"got \(\)"):  # numpy makes None a 0-d NaN
        ur5.dynamics(None, z, z)
    with pytest.raises(pemo.InputError, match=r"shape \(M, 6\)"):
        ur5.dynamics_batch(z, z, z)
    with pytest.raises(pemo.InputError, match="same number of states"):
        ur5.dynamics_batch(np.zeros((3, 6)), np.zeros((2, 6)), np.zeros((3, 6)))
    with pytest.raises(pemo.InputError, match="gravity"):
        pemo.Model.from_urdf(str(ROBOTS / "ur5_robot.urdf"), gravity=[0, 0])


def arm_dict(**changes):
    d = {
        "name": "time_optimal",
        "model": {"urdf": str(ARM / "humanoid_arm.urdf")},
        "trajectory": {"final_time": {"free": True, "initial": 2.0, "min": 0.05, "max": 10.0}},
        "start": {"shoulder_flexion": "-pi/4", "shoulder_abduction": 0, "elbow": 0},
        "goal": {"shoulder_flexion": "pi/4", "shoulder_abduction": 0, "elbow": "pi/4"},
        "cost": {"plugin": "time_optimal"},
    }
    d.update(changes)
    return d


def test_dict_errors_carry_the_parser_messages(tmp_path):
    # The same mistake in a file and in a dict: the same message after the file name.
    text = (ARM / "time_optimal.yaml").read_text().replace("samples: 100", "samples: lots")
    text = text.replace("urdf: humanoid_arm.urdf", f"urdf: {ARM / 'humanoid_arm.urdf'}")
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    with pytest.raises(pemo.InputError) as from_file:
        pemo.Problem.from_file(bad)
    with pytest.raises(pemo.InputError) as from_dict:
        pemo.Problem.from_dict(arm_dict(trajectory={"samples": "lots"}))
    tail = "trajectory.samples: expected an integer"
    assert str(from_file.value).endswith(tail)
    assert str(from_dict.value).endswith(tail)
    assert "<dict>" in str(from_dict.value)
    assert str(from_file.value).startswith(str(bad))

    with pytest.raises(pemo.InputError, match="<dict>:1: colour: unknown key"):
        pemo.Problem.from_dict(arm_dict(colour="red"))
    with pytest.raises(pemo.InputError, match="unknown joint 'knee'"):
        pemo.Problem.from_dict(arm_dict(goal={"knee": 1}))
    with pytest.raises(pemo.InputError, match="goal.shoulder_flexion: expected a number, got '.nan'"):
        pemo.Problem.from_dict(arm_dict(goal={"shoulder_flexion": math.nan,
                                              "shoulder_abduction": 0, "elbow": 0}))
    with pytest.raises(pemo.InputError):
        pemo.Problem.from_dict(arm_dict(start=object()))
    with pytest.raises(pemo.InputError, match="a problem is a dict"):
        pemo.Problem.from_dict(["model"])


def test_plugin_and_solver_errors():
    with pytest.raises(pemo.PluginError, match="cost.plugin: cost plugin 'no_such_cost' not found"):
        pemo.Problem.from_dict(arm_dict(cost={"plugin": "no_such_cost"}))
    # Checked by pemo against the parameters the plugin declares: invalid input, with the key.
    with pytest.raises(pemo.InputError,
                       match="cost.parameters.colour: unknown parameter of cost plugin 'joint_load'"):
        pemo.Problem.from_dict(arm_dict(cost={"plugin": "joint_load",
                                              "parameters": {"colour": 1}}))
    problem = pemo.Problem.from_dict(arm_dict())
    with pytest.raises(pemo.InputError, match="unknown backend 'fastest'"):
        pemo.solve(problem, backend="fastest")
    with pytest.raises(pemo.InputError, match="unknown solver option"):
        pemo.solve(problem, options={"speed": 3})
    with pytest.raises(pemo.InputError, match="ipopt.no_such_option"):
        pemo.solve(problem, backend="ipopt", options={"ipopt.no_such_option": 1})
    with pytest.raises(pemo.InputError, match="options: expected a dict"):
        pemo.solve(problem, options=[1])


def test_python_cost_failures_are_reported_not_crashes():
    problem = pemo.Problem.from_dict(arm_dict(trajectory={"samples": 20}))

    class Raises:
        def running(self, sample):
            raise ValueError("the cost is broken")

    class BadShape:
        def running(self, sample):
            return 1.0, {"q": np.zeros(5)}

    class BadKey:
        def running(self, sample):
            return 1.0, {"speed": 1.0}

    class NotANumber:
        def running(self, sample):
            return "cheap"

    class NaN:
        def running(self, sample):
            return math.nan

    expect = {Raises: "ValueError: the cost is broken",
              BadShape: r"partial 'q' must have shape \(3,\)",
              BadKey: "unknown partial 'speed'",
              NotANumber: "cheap",
              NaN: "returned nan"}
    for cls, message in expect.items():
        result = pemo.solve(problem, cost=cls())
        assert result.status == "evaluation_error", cls
        assert not result.success
        assert re.search(message, result.message), result.message
    with pytest.raises(pemo.InputError, match="running"):
        pemo.solve(problem, cost=object())

    class UnknownJoint:
        wrench_joints = ["knee"]

        def running(self, sample):
            return 1.0

    with pytest.raises(pemo.PluginError, match="wrench of joint 'knee'"):
        pemo.solve(problem, cost=UnknownJoint())


def test_trajectory_rejects_times_outside():
    result = pemo.solve(pemo.Problem.from_dict(arm_dict(trajectory={"samples": 20})))
    traj = result.trajectory
    with pytest.raises(pemo.InputError, match="not a time in"):
        traj.q([0.0, traj.final_time * 2])
    with pytest.raises(pemo.InputError, match="not a time in"):
        traj.tau(math.nan)
    with pytest.raises(pemo.InputError, match="1-D"):
        traj.q(np.zeros((2, 2)))
