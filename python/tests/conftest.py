# Shared fixtures of the Python module's tests: the built gur program (for
# the comparisons with `gur eval`, `gur validate`, ... of the same inputs)
# and the repository's examples. CTest sets GUR_BINARY and GUR_SOURCE_DIR
# and puts the module on PYTHONPATH (python/CMakeLists.txt).
import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("GUR_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
EXAMPLES = SOURCE_DIR / "examples"


def default_task_dict():
    return json.loads((EXAMPLES / "peg-in-hole.json").read_text())


@pytest.fixture
def task_dict():
    return default_task_dict()


@pytest.fixture(scope="session")
def gur_binary():
    path = os.environ.get("GUR_BINARY")
    if not path or not os.path.exists(path):
        pytest.skip("GUR_BINARY (the built gur program) is not set")
    return path


def run_gur(binary, args, stdin=None):
    """The gur program's exit code and standard output parsed as JSON."""
    r = subprocess.run([binary, *args], input=stdin, capture_output=True, text=True, check=False)
    return r.returncode, json.loads(r.stdout) if r.stdout.strip() else None
