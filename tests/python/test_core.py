"""kinsim.core: normals and descriptors equal to `kinsim normals` and `kinsim describe`."""

import numpy as np
import pytest

import kinsim
from conftest import read_signature_pcd, run_kinsim


@pytest.fixture(scope="module")
def cloud(cli_render):
    return cli_render / "cloud" / "000000.pcd"


@pytest.fixture(scope="module")
def cli_normals(cloud, tmp_path_factory):
    out = tmp_path_factory.mktemp("normals") / "normals.pcd"
    run_kinsim("normals", cloud, out, "--radius", 0.03, "--threads", 2)
    return out


@pytest.mark.parametrize("method", ["exact", "fast"])
def test_normals_equal_the_cli(cloud, tmp_path, method):
    out = tmp_path / "n.pcd"
    run_kinsim("normals", cloud, out, "--radius", 0.03, "--method", method, "--threads", 2)
    expected = kinsim.core.read_pcd(out)
    points = kinsim.core.read_pcd(cloud)["points"]
    n, c = kinsim.core.normals(points, radius=0.03, method=method, threads=2, with_curvature=True)
    assert n.shape == points.shape and n.dtype == np.float32 and c.shape == points.shape[:2]
    assert np.array_equal(n, expected["normals"], equal_nan=True)
    assert np.array_equal(c, expected["curvature"], equal_nan=True)
    assert np.isfinite(n).any()


def test_normals_of_a_rendered_frame_and_unorganized_points(cloud):
    f = kinsim.Simulator(kinsim.Scene.default(), sensor="kinect-qvga", noise="kinect", seed=1,
                         frames=1, threads=2).render(0)
    n = kinsim.core.normals(f.points, radius=0.03)
    expected = kinsim.core.normals(kinsim.core.read_pcd(cloud)["points"], radius=0.03)
    assert np.array_equal(n, expected, equal_nan=True)
    # An unorganized cloud takes the search-based path: PCL's sums in PCL's order.
    pts = f.points[100:130, 140:180].reshape(-1, 3)
    pts = pts[np.isfinite(pts).all(axis=1)]
    m = kinsim.core.normals(pts, radius=0.03)
    ok = np.isfinite(m).all(axis=1)
    assert m.shape == pts.shape and ok.mean() > 0.9
    np.testing.assert_allclose(np.linalg.norm(m[ok], axis=1), 1, atol=1e-5)


def indices_file(path, idx):
    path.write_text("".join("%d\n" % i for i in idx))
    return path


@pytest.mark.parametrize("name,bins", [("pfh", 125), ("fpfh", 33)])
def test_histograms_equal_the_cli(cli_normals, tmp_path, name, bins):
    pcd = kinsim.core.read_pcd(cli_normals)
    valid = np.flatnonzero(np.isfinite(pcd["points"][..., 0]).ravel())
    idx = valid[:: len(valid) // 40][:40]
    out = tmp_path / (name + ".pcd")
    run_kinsim("describe", cli_normals, out, "--descriptor", name, "--radius", 0.03,
               "--indices", indices_file(tmp_path / "idx.txt", idx), "--threads", 2)
    h = getattr(kinsim.core, name)(pcd["points"], pcd["normals"], radius=0.03, indices=idx,
                                   threads=2)
    assert h.shape == (len(idx), bins) and h.dtype == np.float32
    assert np.array_equal(h, read_signature_pcd(out, name))
    # Without indices: every pixel, NaN rows where no return.
    small = pcd["points"][60:80, 100:130], pcd["normals"][60:80, 100:130]
    all_h = getattr(kinsim.core, name)(*small, radius=0.03)
    assert all_h.shape == (20, 30, bins)


def test_vfh_equals_the_cli(cli_render, cli_normals, tmp_path):
    pcd = kinsim.core.read_pcd(cli_normals)
    labels = kinsim.core.read_pcd(cli_render / "cloud" / "000000.pcd")["labels"]
    ball = np.flatnonzero(((labels == 5) & np.isfinite(pcd["points"][..., 0])).ravel())
    out = tmp_path / "vfh.pcd"
    run_kinsim("describe", cli_normals, out, "--descriptor", "vfh",
               "--indices", indices_file(tmp_path / "ball.txt", ball))
    h = kinsim.core.vfh(pcd["points"], pcd["normals"], indices=ball)
    assert h.shape == (308,) and h.dtype == np.float32
    assert np.array_equal(h, read_signature_pcd(out, "vfh")[0])


def test_bad_core_input():
    pts = np.zeros((10, 10, 3), np.float32)
    with pytest.raises(ValueError, match=r"points: expected an \(H, W, 3\) or \(N, 3\) array"):
        kinsim.core.normals(np.zeros((10, 10), np.float32))
    with pytest.raises(ValueError, match="indices: index 100 outside the cloud of 100 points"):
        kinsim.core.pfh(pts, pts, radius=0.03, indices=[100])
    with pytest.raises(ValueError, match="normals: expected the shape of points"):
        kinsim.core.fpfh(pts, pts[:5], radius=0.03)
    with pytest.raises(ValueError, match="the fast method needs an organized cloud"):
        kinsim.core.normals(pts.reshape(-1, 3), method="fast")
