"""Shared helpers: the C++ apps that are the package's reference, run on the same inputs.

scripts/test sets DIPOLE_APPS_DIR to the release build's apps (build/release/apps) and runs
every comparison; without it (an installed package's tests, no C++ build) those tests skip,
saying why, and the others run. The package under test is the installed one: the source tree
(python/, which holds python/dipole without its compiled _core) is taken off sys.path, where
`python -m pytest` run from python/ would have put it.
"""
import os
import pathlib
import re
import subprocess
import sys

_SOURCE = pathlib.Path(__file__).resolve().parents[1]
sys.path[:] = [p for p in sys.path if pathlib.Path(p or os.getcwd()).resolve() != _SOURCE]

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


def oracle(module):
    """An oracle's module (an independent implementation from PyPI). In scripts/test (which sets
    DIPOLE_APPS_DIR and installs them) a missing one is an error; elsewhere (an installed
    package's tests in a bare venv) the tests that need it skip, saying so."""
    import importlib

    if os.environ.get("DIPOLE_APPS_DIR"):
        return importlib.import_module(module)
    return pytest.importorskip(module, reason=f"{module} is not installed (scripts/test-python "
                               "installs the oracles)")


def need(path):
    """path, or a skip where the tests run without the repository around them (an sdist's
    tests against the installed package): its test data are the repository's."""
    if not pathlib.Path(path).exists():
        pytest.skip(f"{path} is not here: the repository's test data (scripts/test has them)")
    return path


def app(name):
    apps = os.environ.get("DIPOLE_APPS_DIR")
    if not apps:
        pytest.skip("DIPOLE_APPS_DIR is not set: the comparison with the C++ apps runs in "
                    "scripts/test (point it at build/release/apps)")
    path = pathlib.Path(apps) / name
    if not path.is_file():
        pytest.fail(f"DIPOLE_APPS_DIR: {path} not found: build the release preset first")
    return str(path)


def run_app(name, args, stdin=""):
    """(exit status, stdout, stderr) of an app."""
    r = subprocess.run([app(name), *args], input=stdin, capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr


def read_csv(text):
    """A header line and rows of shortest round-trip doubles: Python's float() reads each back
    to the very double the app printed."""
    lines = text.splitlines()
    header = lines[0].split(",")
    rows = np.array([[float(x) for x in line.split(",")] for line in lines[1:]], dtype=np.float64)
    return header, rows.reshape(len(lines) - 1, len(header))


# The Python arguments whose names are not the flag's own (dipole/io/track_cli.hpp).
_ARGUMENT_OF_FLAG = {"--ephemeris-frame": "frame_in", "--dut1": "dut1_s"}


def as_arguments(message):
    """An app's message with each flag named as the Python argument that sets it, as the
    package words it ("--r0-km and --altitude-km" -> "r0_km and altitude_km")."""
    return re.sub(r"--[a-z0-9]+(?:-[a-z0-9]+)*",
                  lambda m: _ARGUMENT_OF_FLAG.get(m.group(0), m.group(0)[2:].replace("-", "_")),
                  message)


def cli_error(name, args, stdin=""):
    """The app's one-line message for a bad input (after 'name: '), checking it exits 2."""
    status, _, err = run_app(name, args, stdin)
    assert status == 2, err
    first = err.splitlines()[0]
    prefix = name + ": "
    assert first.startswith(prefix), first
    return first[len(prefix):]
