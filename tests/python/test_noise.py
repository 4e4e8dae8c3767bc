"""kinsim.kinect_noise: the Kinect model on any depth map."""

import numpy as np
import pytest

import kinsim

H, W = 240, 320
K = np.array([[290.0, 0.0, 159.5], [0.0, 290.0, 119.5], [0.0, 0.0, 1.0]])

PLANE_SCENE = """
sensor: kinect-qvga
seed: 1
frames: 1
noise: kinect
camera:
  pose: {position: [0, 0, 0], rotation_deg: [0, 0, 0]}
objects:
  - name: wall
    class: wall
    shape: {type: plane, size: [4, 4]}
    pose: {position: [1.5, 0, 0], rotation_deg: [0, 90, 0]}
    color: [204, 204, 204]
"""


def plane(z=1.5):
    return np.full((H, W), z, np.float32)


def test_clean_recast_gives_the_map_back():
    d = plane()
    d[:, :100] = 1.0  # a step: the surface breaks there, both sides come back
    d[10:20, 10:20] = np.nan
    out = kinsim.kinect_noise(d, K, profile="none")
    assert out.shape == (H, W) and out.dtype == np.float32
    assert np.array_equal(np.isnan(out), np.isnan(d))
    np.testing.assert_allclose(out[np.isfinite(d)], d[np.isfinite(d)], rtol=1e-6)


@pytest.mark.parametrize("profile,low,high", [("kinect", 0.002, 0.012),
                                              ("kinect-fast", 0.002, 0.012),
                                              ("kinect-white", 0.001, 0.008)])
def test_plausible_sigma_on_a_plane(profile, low, high):
    out = kinsim.kinect_noise(plane(1.5), K, seed=3, profile=profile)
    residual = out[40:200, 60:260] - 1.5
    sigma = np.nanstd(residual)
    assert low < sigma < high, sigma  # Nguyen et al. 2012: 3.5 mm axial at 1.5 m
    assert abs(np.nanmean(residual)) < 0.003
    assert np.isfinite(out).mean() > 0.9
    # The disparity steps are whole millimetres.
    finite = out[np.isfinite(out)]
    np.testing.assert_allclose(finite * 1000, np.round(finite * 1000), atol=1e-3)


def test_deterministic_per_seed():
    a = kinsim.kinect_noise(plane(), K, seed=1)
    b = kinsim.kinect_noise(plane(), K, seed=1, threads=1)
    c = kinsim.kinect_noise(plane(), K, seed=2)
    d = kinsim.kinect_noise(plane(), K, seed=1, frame=1)
    assert np.array_equal(a, b, equal_nan=True)
    assert not np.array_equal(a, c, equal_nan=True)
    assert not np.array_equal(a, d, equal_nan=True)


def test_equals_the_renderer_on_its_own_ground_truth():
    sim = kinsim.Simulator(kinsim.Scene.from_yaml(PLANE_SCENE), threads=2)
    f = sim.render(0)
    # The plane's colour (luma 0.8) is the reflectance kinect_noise gives a map without colours.
    out = kinsim.kinect_noise(f.gt_depth, f.K, seed=1)
    assert np.array_equal(out, f.depth, equal_nan=True)


def test_frame_and_colours():
    rgb = np.full((H, W, 3), 120, np.uint8)
    f = kinsim.kinect_noise(plane(), K, rgb=rgb, return_frame=True)
    assert isinstance(f, kinsim.Frame)
    assert np.array_equal(f.rgb, rgb)
    assert np.allclose(f.gt_depth, 1.5)
    assert f.depth.shape == (H, W)


def test_bad_input():
    with pytest.raises(ValueError, match="divide it by 1000"):
        kinsim.kinect_noise(np.full((H, W), 1500, np.uint16), K)
    with pytest.raises(ValueError, match=r"expected an \(H, W\) array"):
        kinsim.kinect_noise(np.zeros((H, W, 3), np.float32), K)
    with pytest.raises(ValueError, match=r"K: expected a \(3, 3\)"):
        kinsim.kinect_noise(plane(), np.eye(4))
    with pytest.raises(ValueError, match="seed must be >= 0"):
        kinsim.kinect_noise(plane(), K, seed=-1)
    with pytest.raises(FileNotFoundError, match="cannot open"):
        kinsim.kinect_noise(plane(), K, profile="no-such-profile.yaml")
