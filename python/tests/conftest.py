"""Shared helpers of the Python tests: the command-line program of the same
build (the C++ results to compare with) and the source folder."""
import json
import os
import pathlib
import subprocess

import pytest

import hybridyn

SOURCE_DIR = pathlib.Path(os.environ.get("HYBRIDYN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


def cli_path():
    """The hybridyn program of this build: $HYBRIDYN_CLI (CTest sets it), else beside the module."""
    if os.environ.get("HYBRIDYN_CLI"):
        return os.environ["HYBRIDYN_CLI"]
    return str(pathlib.Path(hybridyn.__file__).resolve().parent.parent / "bin" / "hybridyn")


def have_generator():
    flag = os.environ.get("HYBRIDYN_HAVE_GENERATOR")
    if flag is not None:
        return flag == "1"
    return (pathlib.Path(cli_path()).parent / "hybridyn-gen").exists()


def have_urdf():
    """Whether hybridyn-gen reads URDF (built with urdfdom)."""
    return have_generator() and os.environ.get("HYBRIDYN_HAVE_URDF", "1") == "1"


def run_cli(*args, expect_ok=True):
    """Runs the program with an argument vector (no shell); returns (stdout, stderr)."""
    r = subprocess.run([cli_path(), *map(str, args)], capture_output=True, text=True, timeout=600)
    if expect_ok and r.returncode != 0:
        raise AssertionError(f"hybridyn {' '.join(map(str, args))} failed ({r.returncode}):\n{r.stdout}{r.stderr}")
    if not expect_ok and r.returncode == 0:
        raise AssertionError(f"hybridyn {' '.join(map(str, args))} succeeded, a refusal was expected:\n{r.stdout}")
    return r.stdout, r.stderr


def cli_json(*args):
    return json.loads(run_cli(*args, "--json")[0])


def state_argument(q, qd, qdd):
    """--state q,qd,qdd with every value round-trip exact (repr)."""
    return ",".join(repr(float(x)) for v in (q, qd, qdd) for x in v)


def cli_error_message(stderr):
    prefix = "hybridyn: error: "
    line = stderr.strip()
    assert line.startswith(prefix), stderr
    return line[len(prefix):]


@pytest.fixture(scope="session")
def prs3():
    return hybridyn.Model("3prs_rrp")


@pytest.fixture(scope="session")
def fourbar():
    return hybridyn.Model("fourbar")
