# The examples of docs/python.md and the README's Python example run as
# written (from the repository's top directory, as the docs say).
import os
import re
import subprocess
import sys

import pytest

import gur
from conftest import SOURCE_DIR


def python_blocks(path):
    return re.findall(r"```python\n(.*?)```", path.read_text(), flags=re.S)


def run(code):
    env = dict(os.environ)
    r = subprocess.run([sys.executable, "-c", code], cwd=SOURCE_DIR, env=env,
                       capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stderr


@pytest.mark.parametrize("index", range(len(python_blocks(SOURCE_DIR / "docs" / "python.md"))))
def test_the_guide_s_example_runs(index):
    code = python_blocks(SOURCE_DIR / "docs" / "python.md")[index]
    if "gur.execute(" in code and not hasattr(gur, "execute"):
        pytest.skip("built without gur::sim")
    run(code)


def test_the_readme_s_example_runs_and_has_five_lines():
    blocks = python_blocks(SOURCE_DIR / "README.md")
    assert len(blocks) == 1
    assert len(blocks[0].strip().splitlines()) == 5
    run(blocks[0])
