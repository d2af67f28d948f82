"""A cost written in Python reaches the optimum of the compiled plugin of the same cost."""

import numpy as np

import pemo
from conftest import ARM
from costs import FinalTime, JointLoad


def test_python_joint_load_matches_the_plugin():
    problem = pemo.Problem.from_file(ARM / "joint_load.yaml")
    compiled = pemo.solve(problem)
    cost = JointLoad("shoulder_flexion", index=0)
    python = pemo.solve(problem, cost=cost)
    assert compiled.success and python.success, python.message
    assert python.summary["cost"]["name"] == "python"
    assert cost.calls > 0
    # The same arithmetic as the plugin, so the same iterates and optimum. SLSQP stops short of
    # the certificate here and pemo restarts it twice, the last time with tolerance 1e-14, where
    # the last bits of the two costs' rounding steer its final steps: the control points agree
    # to 1e-10 (measured 7.8e-11), not to the last bit.
    assert python.iterations == compiled.iterations
    assert [c["iterations"] for c in python.summary["continuations"]] == \
        [c["iterations"] for c in compiled.summary["continuations"]]
    assert abs(python.objective / compiled.objective - 1) < 1e-12
    np.testing.assert_allclose(python.trajectory.coefficients, compiled.trajectory.coefficients,
                               rtol=0, atol=1e-10)


def test_python_cost_in_a_problem_dict():
    problem = pemo.Problem.from_dict({
        "model": {"urdf": str(ARM / "humanoid_arm.urdf")},
        "trajectory": {"final_time": 2.0, "samples": 40},
        "start": {"shoulder_flexion": "-pi/4", "shoulder_abduction": 0, "elbow": 0},
        "goal": {"shoulder_flexion": "pi/4", "shoulder_abduction": 0, "elbow": "pi/4"},
        "cost": {"plugin": JointLoad("shoulder_flexion", index=0)},
    })
    assert problem.cost == "python"
    python = pemo.solve(problem)
    plugin = pemo.solve(pemo.Problem.from_dict({
        "model": {"urdf": str(ARM / "humanoid_arm.urdf")},
        "trajectory": {"final_time": 2.0, "samples": 40},
        "start": {"shoulder_flexion": "-pi/4", "shoulder_abduction": 0, "elbow": 0},
        "goal": {"shoulder_flexion": "pi/4", "shoulder_abduction": 0, "elbow": "pi/4"},
        "cost": {"plugin": "joint_load", "parameters": {"joint": "shoulder_flexion"}},
    }))
    assert python.success and plugin.success
    assert abs(python.objective / plugin.objective - 1) < 1e-9


def test_terminal_cost_final_time_matches_time_optimal():
    # Unscaled SLSQP: its preconditioned runs start from Hessians weighted with the certificate's
    # least-squares multipliers, whose active sets follow the last bits in which Phi = t_f and the
    # plugin's integral of L = 1 differ, so the two solves would end at certified points of the
    # same optimum that differ by ~1e-8 in t_f (within the constraint tolerance), not on one path.
    problem = pemo.Problem.from_file(ARM / "time_optimal.yaml",
                                     overrides={"solver.options.nlopt.precondition": 0})
    compiled = pemo.solve(problem)
    python = pemo.solve(problem, cost=FinalTime())
    assert compiled.success and python.success, python.message
    assert abs(python.final_time / compiled.final_time - 1) < 1e-9
    assert abs(python.objective - python.final_time) < 1e-12
