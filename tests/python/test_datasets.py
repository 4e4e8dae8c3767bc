"""kinsim.datasets: a folder `kinsim dataset` wrote, as a torch-style Dataset."""

import sys

import numpy as np
import pytest

import kinsim
from conftest import cli_error, run_kinsim

SPEC = """description: tiny
seed: 5
sensors: [kinect-qvga]
views:
  azimuths_deg: [0, 90]
  distances: [1.5]
  sensor_height: 1.0
models:
  - {generator: chair, count: 1, first_seed: 0, split: train, noise: none}
  - {generator: mug, count: 1, first_seed: 0, split: test, noise: kinect}
"""


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    root = tmp_path_factory.mktemp("dataset")
    (root / "spec.yaml").write_text(SPEC)
    run_kinsim("dataset", root / "spec.yaml", "--out", root / "out", "--threads", 2)
    return root / "out"


def test_samples(dataset):
    ds = kinsim.datasets.open(dataset)
    assert len(ds) == 4 and ds.classes == ["chair", "mug"]
    s = ds[0]
    for name, shape, dtype in [("points", (240, 320, 3), np.float32),
                               ("depth", (240, 320), np.float32),
                               ("rgb", (240, 320, 3), np.uint8),
                               ("labels", (240, 320), np.uint16), ("K", (3, 3), np.float64),
                               ("camera_pose", (4, 4), np.float64),
                               ("object_in_camera", (4, 4), np.float64)]:
        assert s[name].shape == shape and s[name].dtype == dtype, name
    assert s["object_points"].ndim == 2 and s["object_points"].shape[1] == 3
    assert s["object_rgb"].dtype == np.uint8
    assert s["key"] == "chair-0/kinect-qvga/d1500_az000"
    assert s["class"] == "chair" and s["class_id"] == 1 and s["split"] == "train"
    assert s["view"]["azimuth_deg"] == 0.0
    # The object's points are the label-1 pixels that returned depth.
    obj = (s["labels"] == 1) & np.isfinite(s["depth"])
    assert obj.sum() == len(s["object_points"]) == s["object_points_count"]
    assert set(np.unique(s["labels"])) <= {0, 1, 2}
    assert np.array_equal(np.isnan(s["depth"]), np.isnan(s["points"]).any(axis=2))
    # The object's pose in the camera is the camera's inverse times the object's pose.
    expected = np.linalg.inv(s["camera_pose"]) @ s["object_pose"]
    np.testing.assert_allclose(s["object_in_camera"], expected, atol=1e-9)
    pcd = kinsim.core.read_pcd(dataset / "samples/chair-0/kinect-qvga/d1500_az000.pcd")
    assert np.array_equal(s["points"], pcd["points"], equal_nan=True)
    assert ds[-1]["key"] == "mug-0/kinect-qvga/d1500_az090"
    with pytest.raises(IndexError):
        ds[4]


def test_torch_style_use(dataset):
    ds = kinsim.datasets.open(dataset, split="test", transform=lambda s: s["depth"])
    assert len(ds) == 2
    batch = np.stack([ds[i] for i in range(len(ds))])
    assert batch.shape == (2, 240, 320)
    assert "torch" not in sys.modules  # nothing here imports it


def test_missing_folder(tmp_path):
    missing = tmp_path / "none"
    with pytest.raises(FileNotFoundError) as e:
        kinsim.datasets.open(missing)
    assert str(e.value) == cli_error("dataset", "--verify", missing)


def test_a_bop_folder_is_refused(tmp_path):
    (tmp_path / "spec.yaml").write_text("views: {azimuths_deg: [0], distances: [1.5]}\n"
                                        "models: [{generator: mug}]\n")
    run_kinsim("dataset", tmp_path / "spec.yaml", "--out", tmp_path / "bop", "--format", "bop")
    with pytest.raises(ValueError, match="in the bop layout"):
        kinsim.datasets.open(tmp_path / "bop")
