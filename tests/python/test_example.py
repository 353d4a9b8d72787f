"""examples/python/characterize_scan.py draws the characterized office scan into a PNG."""

import os
import pathlib
import subprocess
import sys

import matplotlib.image
import numpy as np

import rampart


def test_the_example_draws_a_characterized_real_scan(source, tmp_path):
    out = tmp_path / "office.png"
    env = dict(os.environ, PYTHONPATH=str(pathlib.Path(rampart.__file__).resolve().parents[1]))
    p = subprocess.run([sys.executable, str(source / "examples/python/characterize_scan.py"),
                        "--out", str(out)], capture_output=True, text=True, cwd=tmp_path, env=env)
    assert p.returncode == 0, p.stderr
    assert f"wrote {out}" in p.stdout
    assert "ledge-750: regions 0 -> " in p.stdout
    assert out.stat().st_size > 20_000
    img = matplotlib.image.imread(out)
    assert img.shape[0] >= 600 and img.shape[1] >= 600
    rgb = img[..., :3].reshape(-1, 3)
    # a picture, not a blank: many distinct colours, and the features' red dots among them
    assert len(np.unique((rgb * 255).astype(np.uint8), axis=0)) > 100
    red = (rgb[:, 0] > 0.9) & (rgb[:, 1] < 0.1) & (rgb[:, 2] < 0.1)
    assert red.sum() > 50
