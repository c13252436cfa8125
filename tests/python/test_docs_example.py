"""Purpose: the example of docs/PYTHON.md runs as written, headless (matplotlib's Agg
backend), from a folder that sees the repository's maps, and draws the CCR into ccr.png."""
import os
import re
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image
import numpy as np

from conftest import SOURCE_DIR

MARKER = "<!-- example: run by tests/python/test_docs_example.py -->"


def example_code():
    text = (SOURCE_DIR / "docs/PYTHON.md").read_text()
    assert MARKER in text, "docs/PYTHON.md lost the example's marker"
    match = re.match(r"\s*```python\n(.*?)\n```", text.split(MARKER, 1)[1], re.S)
    assert match, "no ```python block right after the marker"
    return match.group(1)


def test_the_example_plans_and_plots(tmp_path):
    (tmp_path / "maps").symlink_to(SOURCE_DIR / "maps")
    env = dict(os.environ, MPLBACKEND="Agg")
    env.pop("DISPLAY", None)
    done = subprocess.run([sys.executable, "-c", example_code()], cwd=tmp_path, env=env, capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert re.match(r"^simple: coverage 0\.\d{3} \(\d+\.\d of \d+\.\d m\^2\), \d+ steps, \d+\.\d\d s$", lines[0]), lines
    assert re.match(r"^simulator: \d+ trials, 0 violations$", lines[1]), lines
    image = matplotlib.image.imread(tmp_path / "ccr.png")
    assert image.shape[:2] == (720, 720)  # 6 x 6 inches at 120 dpi
    # The CCR is drawn: many pixels of tab:green (0.17, 0.63, 0.17) blended at alpha 0.7.
    rgb = image[:, :, :3]
    green = (rgb[:, :, 1] > rgb[:, :, 0] + 0.2) & (rgb[:, :, 1] > rgb[:, :, 2] + 0.2)
    assert np.count_nonzero(green) > 0.1 * green.size
