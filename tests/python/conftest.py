"""Fixtures of the Python module's tests: the kinsim command, the source tree, and one QVGA
render of the default scene by the command that the module's frames are compared with.

ctest sets PYTHONPATH (build/python), KINSIM_BINARY and KINSIM_SOURCE_DIR."""

import os
import subprocess

import numpy as np
import pytest

SOURCE_DIR = os.environ.get("KINSIM_SOURCE_DIR",
                            os.path.dirname(os.path.dirname(os.path.dirname(__file__))))
KINSIM = os.environ.get("KINSIM_BINARY", os.path.join(SOURCE_DIR, "build/apps/kinsim/kinsim"))
DEFAULT_SCENE = os.path.join(SOURCE_DIR, "scenes", "default.yaml")


def run_kinsim(*args, check=True):
    """Runs the kinsim command; returns the completed process (stderr as text)."""
    proc = subprocess.run([KINSIM, *map(str, args)], capture_output=True, text=True)
    if check and proc.returncode != 0:
        raise AssertionError("kinsim %s failed: %s" % (" ".join(map(str, args)), proc.stderr))
    return proc


def cli_error(*args):
    """The one-line message the kinsim command fails with, without its 'kinsim: ' prefix."""
    proc = run_kinsim(*args, check=False)
    assert proc.returncode != 0, "kinsim %s did not fail" % " ".join(map(str, args))
    line = proc.stderr.strip().splitlines()[-1]
    assert line.startswith("kinsim: "), line
    return line[len("kinsim: "):]


def read_signature_pcd(path, field):
    """A binary PCD of one float field with COUNT bins (PFH, FPFH, VFH), as (rows, bins)."""
    with open(path, "rb") as f:
        data = f.read()
    header, _, body = data.partition(b"DATA binary\n")
    fields = dict(line.split(b" ", 1) for line in header.splitlines() if b" " in line)
    assert fields[b"FIELDS"].strip() == field.encode()
    bins = int(fields[b"COUNT"])
    return np.frombuffer(body, dtype=np.float32).reshape(-1, bins)


@pytest.fixture(scope="session")
def cli_render(tmp_path_factory):
    """Frames 0 and 1 of the default scene, QVGA, Kinect noise, seed 1, as `kinsim render`
    writes them."""
    out = tmp_path_factory.mktemp("cli_render")
    run_kinsim("render", DEFAULT_SCENE, "--out", out, "--sensor", "kinect-qvga", "--frames", 2,
               "--seed", 1, "--noise", "kinect", "--threads", 2, "--no-preview")
    return out
