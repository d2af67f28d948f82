"""Fixtures of the pemo Python suite. ctest sets PYTHONPATH to the build tree's python/,
PEMO_BIN to the `pemo` executable built with it and PEMO_SOURCE_DIR to the source tree."""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("PEMO_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
ROBOTS = SOURCE / "tests" / "data" / "robots"
ARM = SOURCE / "examples" / "humanoid_arm"


def pemo_bin():
    path = os.environ.get("PEMO_BIN")
    if not path:
        pytest.fail("PEMO_BIN is not set: run the suite through ctest (make test)")
    return path


def run_pemo(*args, expect=0):
    """Runs the pemo command line tool; returns its stdout."""
    done = subprocess.run([pemo_bin(), *map(str, args)], capture_output=True, text=True)
    assert done.returncode == expect, done.stderr
    return done.stdout


def cli_error(*args):
    """The message of a `pemo` run that must fail with exit status 2 (invalid input)."""
    done = subprocess.run([pemo_bin(), *map(str, args)], capture_output=True, text=True)
    assert done.returncode == 2, done.stderr
    return done.stderr


def cli_solve(problem, out_dir, *args):
    """`pemo solve` of a problem file; returns its summary.json."""
    run_pemo("solve", problem, "--out", out_dir, "--every", "0", *args)
    return json.loads((pathlib.Path(out_dir) / "summary.json").read_text())
