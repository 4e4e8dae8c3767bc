"""Bad input raises ValueError or FileNotFoundError with the kinsim command's one-line message
(for option values: the message with the option's name as the argument's, without '--')."""

import numpy as np
import pytest

import kinsim
from conftest import DEFAULT_SCENE, cli_error


def raised(kind, fn, *args, **kw):
    with pytest.raises(kind) as e:
        fn(*args, **kw)
    message = str(e.value)
    assert "\n" not in message
    return message


def test_scene_files(tmp_path):
    missing = tmp_path / "missing.yaml"
    assert raised(FileNotFoundError, kinsim.Scene.load, missing) == cli_error(
        "render", missing, "--out", tmp_path / "out")
    bad = tmp_path / "bad.yaml"
    bad.write_text("sensor: kinect-vga\nframes: 3\nbogus_key: 1\n")
    assert raised(ValueError, kinsim.Scene.load, bad) == cli_error(
        "render", bad, "--out", tmp_path / "out")
    no_mesh = tmp_path / "no_mesh.yaml"
    no_mesh.write_text("objects:\n  - {name: a, class: a, mesh: nowhere.obj}\n")
    scene = kinsim.Scene.load(no_mesh)
    assert raised(ValueError, kinsim.Simulator, scene) == cli_error(
        "render", no_mesh, "--out", tmp_path / "out")


def test_option_values(tmp_path):
    scene = kinsim.Scene.load(DEFAULT_SCENE)
    out = tmp_path / "out"
    for kw, option in [({"sensor": "bogus"}, ["--sensor", "bogus"]),
                       ({"noise": "bogus"}, ["--noise", "bogus"]),
                       ({"strategy": "bogus"}, ["--strategy", "bogus"])]:
        assert raised(ValueError, kinsim.Simulator, scene, **kw) == cli_error(
            "render", DEFAULT_SCENE, "--out", out, *option).lstrip("-")
    profile = tmp_path / "missing-profile.yaml"
    assert raised(FileNotFoundError, kinsim.Simulator, scene, noise_profile=profile) == cli_error(
        "render", DEFAULT_SCENE, "--out", out, "--noise-profile", profile)
    sim = kinsim.Simulator(scene, sensor="kinect-qvga", frames=2, threads=2)
    raised(IndexError, sim.render, 2)
    raised(IndexError, sim.render, -1)


def test_pcd_files(tmp_path):
    missing = tmp_path / "missing.pcd"
    assert raised(FileNotFoundError, kinsim.core.read_pcd, missing) == cli_error(
        "normals", missing, tmp_path / "n.pcd", "--radius", 0.03)
    bad = tmp_path / "bad.pcd"
    bad.write_text("not a pcd\n")
    assert raised(ValueError, kinsim.core.read_pcd, bad) == cli_error(
        "normals", bad, tmp_path / "n.pcd", "--radius", 0.03)


def test_core_options(tmp_path, cli_render):
    cloud = cli_render / "cloud" / "000000.pcd"
    points = kinsim.core.read_pcd(cloud)["points"]
    assert raised(ValueError, kinsim.core.normals, points, method="bogus") == cli_error(
        "normals", cloud, tmp_path / "n.pcd", "--radius", 0.03, "--method", "bogus").lstrip("-")
    raised(ValueError, kinsim.core.normals, points, radius=0.0)
    raised(ValueError, kinsim.core.vfh, points, points, mode="bogus")
    raised(ValueError, kinsim.core.vfh, points, points, indices=np.array([0]))
