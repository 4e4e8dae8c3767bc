"""examples/python/ run and write their pictures."""

import os
import subprocess
import sys

import numpy as np
from PIL import Image

from conftest import SOURCE_DIR

EXAMPLES = os.path.join(SOURCE_DIR, "examples", "python")


def run(script, *args):
    env = dict(os.environ, MPLBACKEND="Agg")
    proc = subprocess.run([sys.executable, os.path.join(EXAMPLES, script), *map(str, args)],
                          capture_output=True, text=True, env=env)
    assert proc.returncode == 0, proc.stderr
    return proc.stdout


def test_render_and_plot(tmp_path):
    out = tmp_path / "frame.png"
    run("render_and_plot.py", "--sensor", "kinect-qvga", "--frame", 3, "--out", out)
    assert Image.open(out).size[0] > 400


def test_noise_depth_png(tmp_path, cli_render):
    clean = cli_render / "depth" / "000000.png"
    out = tmp_path / "noisy.png"
    printed = run("noise_depth_png.py", clean, out, "--seed", 2)
    noisy = np.array(Image.open(out))
    assert noisy.shape == (240, 320) and noisy.max() < 65536
    assert out.read_bytes()[24] == 16  # IHDR bit depth: a 16-bit PNG
    assert "of the returns kept" in printed
    assert (noisy > 0).mean() > 0.5
