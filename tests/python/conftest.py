"""Shared by the module's tests: the tools of the same build, run as a user runs them."""
import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("MCL_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
HATCHBACK = os.path.join(SOURCE_DIR, "examples", "hatchback", "hatchback.mcl")
FIXTURES = os.path.join(SOURCE_DIR, "tests", "generator", "fixtures")


def tool(name):
    """The executable of this build named by $MCL_GEN / $MCL_CHECK (set by CTest)."""
    path = os.environ.get(name)
    if not path:
        pytest.fail("%s is not set; run the tests through ctest (tests/python/CMakeLists.txt)" % name)
    return path


def run(name, *arguments, cwd=None):
    return subprocess.run([tool(name), *map(str, arguments)], capture_output=True, cwd=cwd)


@pytest.fixture
def mcl_gen():
    def call(*arguments, cwd=None):
        return run("MCL_GEN", *arguments, cwd=cwd)
    return call


@pytest.fixture
def mcl_check():
    def call(*arguments, cwd=None):
        return run("MCL_CHECK", *arguments, cwd=cwd)
    return call
