"""Fixtures of the Python binding tests: the source tree and the rampart CLI they compare with.

ctest sets PYTHONPATH to build/python, RAMPART_SOURCE_DIR and RAMPART_CLI (tests/python/CMakeLists.txt).
"""

import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("RAMPART_SOURCE_DIR",
                                     pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def source():
    return SOURCE


@pytest.fixture(scope="session")
def cli():
    """Runs `rampart ARGS…` from the source tree; returns its stdout (asserts exit status 0)."""
    path = os.environ.get("RAMPART_CLI", str(SOURCE / "build/bin/rampart"))

    def run(*args, expect=0):
        p = subprocess.run([path, *map(str, args)], cwd=SOURCE, capture_output=True, text=True)
        assert p.returncode == expect, p.stderr
        return p.stdout

    return run
