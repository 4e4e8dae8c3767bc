"""`kinsim dataset --format bop` read back by an independent numpy reader: the PLY models
projected with cam_K and each image's pose cover the same pixels as mask/, the counts and boxes
of scene_gt_info.json are those of the masks, and depth x depth_scale is the kinsim layout's
depth in mm. Nothing here uses the kinsim module or the BOP writer's code."""

import json
import math

import numpy as np
import pytest
from PIL import Image

from conftest import cli_error, run_kinsim

AZIMUTHS = [0, 100, 200, 300]
DISTANCES = [1.2, 2.0]
MODELS = [("chair", 5, "test"), ("mug", 1, "test"), ("table", 3, "val")]
SPEC = """description: bop check
seed: 2
sensors: [kinect-qvga]
views:
  azimuths_deg: [%s]
  distances: [%s]
  sensor_height: 1.0
room: {furniture: 8, first_seed: 23, half_extent: 3.0}
models:
  - {generator: chair, first_seed: 5, split: test}
  - {generator: mug, first_seed: 1, split: test}
  - {generator: table, first_seed: 3, split: val, room: true}
""" % (", ".join(map(str, AZIMUTHS)), ", ".join(map(str, DISTANCES)))


@pytest.fixture(scope="module")
def folders(tmp_path_factory):
    """The spec in the BOP layout and in the kinsim layout."""
    root = tmp_path_factory.mktemp("bop")
    (root / "spec.yaml").write_text(SPEC)
    run_kinsim("dataset", root / "spec.yaml", "--out", root / "bop", "--format", "bop",
               "--threads", 2)
    run_kinsim("dataset", root / "spec.yaml", "--out", root / "kinsim", "--threads", 2)
    return root / "bop", root / "kinsim"


def read_ply(path):
    """A binary little-endian PLY of float/uchar vertex properties and uchar-int faces."""
    data = path.read_bytes()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().splitlines()
    assert header[1] == "format binary_little_endian 1.0"
    types = {"float": "<f4", "uchar": "u1", "int": "<i4", "double": "<f8"}
    props, counts, element = {}, {}, None
    for line in header:
        words = line.split()
        if words[0] == "element":
            element = words[1]
            counts[element] = int(words[2])
            props[element] = []
        elif words[0] == "property" and words[1] != "list":
            props[element].append((words[2], types[words[1]]))
        elif words[0] == "property":
            assert words[2:] == ["uchar", "int", "vertex_indices"], line
    vertex_dtype = np.dtype(props["vertex"])
    vertices = np.frombuffer(data, vertex_dtype, counts["vertex"], end)
    face_dtype = np.dtype([("n", "u1"), ("i", "<i4", 3)])
    faces = np.frombuffer(data, face_dtype, counts["face"], end + vertex_dtype.itemsize *
                          counts["vertex"])
    assert (faces["n"] == 3).all()
    assert end + vertex_dtype.itemsize * counts["vertex"] + 13 * counts["face"] == len(data)
    return vertices, faces["i"]


def rasterize(points_mm, faces, K, R, t, width, height):
    """The pixels (centres at integer coordinates) that the model's triangles cover."""
    cam = points_mm @ R.T + t
    assert (cam[:, 2] > 0).all()
    uv = cam[:, :2] / cam[:, 2:] * [K[0, 0], K[1, 1]] + [K[0, 2], K[1, 2]]
    mask = np.zeros((height, width), bool)
    for tri in uv[faces]:
        lo = np.maximum(np.ceil(tri.min(0)), 0).astype(int)
        hi = np.minimum(np.floor(tri.max(0)), [width - 1, height - 1]).astype(int)
        if (hi < lo).any():
            continue
        x, y = np.meshgrid(np.arange(lo[0], hi[0] + 1), np.arange(lo[1], hi[1] + 1))
        edges = []
        for a, b in ((0, 1), (1, 2), (2, 0)):
            d = tri[b] - tri[a]
            edges.append(d[0] * (y - tri[a][1]) - d[1] * (x - tri[a][0]))
        e = np.stack(edges)
        inside = (e >= 0).all(0) | (e <= 0).all(0)
        mask[y[inside], x[inside]] = True
    return mask


def box(mask):
    ys, xs = np.nonzero(mask)
    if len(xs) == 0:
        return [-1, -1, -1, -1]
    return [int(xs.min()), int(ys.min()), int(xs.max() - xs.min() + 1),
            int(ys.max() - ys.min() + 1)]


def read_frame_pcd(path):
    """z (m) and label of a kinsim PointXYZRGBL frame, (H, W) each."""
    data = path.read_bytes()
    header, _, body = data.partition(b"DATA binary\n")
    fields = dict(line.split(b" ", 1) for line in header.splitlines() if b" " in line)
    w, h = int(fields[b"WIDTH"]), int(fields[b"HEIGHT"])
    rec = np.frombuffer(body, np.dtype([("x", "<f4"), ("y", "<f4"), ("z", "<f4"),
                                        ("rgba", "<u4"), ("label", "<u4")]), w * h)
    return rec["z"].reshape(h, w), rec["label"].reshape(h, w)


def images():
    """(scene folder, im_id, kinsim sample key) as docs/datasets.md maps them."""
    for scene_id, (generator, seed, split) in enumerate(MODELS, start=1):
        for d, distance in enumerate(DISTANCES):
            for a, azimuth in enumerate(AZIMUTHS):
                key = "%s-%d/kinect-qvga/d%04d_az%03d" % (generator, seed,
                                                           round(distance * 1000), azimuth)
                yield "%s/%06d" % (split, scene_id), d * len(AZIMUTHS) + a, key


def png(path):
    return np.asarray(Image.open(path))


def test_models_in_mm_with_their_info(folders):
    bop, _ = folders
    info = json.loads((bop / "models/models_info.json").read_text())
    assert sorted(info, key=int) == ["1", "2", "3"]
    for obj_id in info:
        v, faces = read_ply(bop / ("models/obj_%06d.ply" % int(obj_id)))
        p = np.stack([v["x"], v["y"], v["z"]], 1).astype(np.float64)
        n = np.linalg.norm(np.stack([v["nx"], v["ny"], v["nz"]], 1), axis=1)
        assert np.allclose(n[n > 0], 1, atol=1e-5) and (n > 0).mean() > 0.99
        assert {"red", "green", "blue"} <= set(v.dtype.names)
        assert faces.max() < len(p)
        diameter = max(np.linalg.norm(p[i:i + 256, None] - p[None], axis=2).max()
                       for i in range(0, len(p), 256))
        e = info[obj_id]
        assert e["diameter"] == pytest.approx(diameter, rel=1e-6)
        for k, axis in enumerate("xyz"):
            assert e["min_" + axis] == pytest.approx(p[:, k].min(), abs=1e-3)
            assert e["size_" + axis] == pytest.approx(np.ptp(p[:, k]), abs=1e-3)
        assert 50 < e["size_z"] < 3000  # mm


def test_projected_models_cover_the_masks(folders):
    bop, kinsim = folders
    models = {}
    seen = truncated = 0
    for scene, im_id, key in images():
        camera = json.loads((bop / scene / "scene_camera.json").read_text())[str(im_id)]
        gts = json.loads((bop / scene / "scene_gt.json").read_text())[str(im_id)]
        info = json.loads((bop / scene / "scene_gt_info.json").read_text())[str(im_id)]
        assert len(gts) == 1 and len(info) == 1
        gt, gi = gts[0], info[0]
        K = np.array(camera["cam_K"]).reshape(3, 3)
        R = np.array(gt["cam_R_m2c"]).reshape(3, 3)
        t = np.array(gt["cam_t_m2c"])
        assert np.allclose(R @ R.T, np.eye(3), atol=1e-9)
        if gt["obj_id"] not in models:
            v, faces = read_ply(bop / ("models/obj_%06d.ply" % gt["obj_id"]))
            models[gt["obj_id"]] = (np.stack([v["x"], v["y"], v["z"]], 1).astype(float), faces)
        mask = png(bop / scene / ("mask/%06d_000000.png" % im_id))
        visib = png(bop / scene / ("mask_visib/%06d_000000.png" % im_id))
        depth = png(bop / scene / ("depth/%06d.png" % im_id))
        rgb = png(bop / scene / ("rgb/%06d.png" % im_id))
        assert mask.dtype == np.uint8 and set(np.unique(mask)) <= {0, 255}
        assert depth.dtype in (np.uint16, np.int32) and rgb.shape == mask.shape + (3,)
        h, w = mask.shape
        projected = rasterize(*models[gt["obj_id"]], K, R, t, w, h)
        m = mask > 0
        iou = (projected & m).sum() / (projected | m).sum()
        assert iou >= 0.98, (scene, im_id, iou)

        # Counts and boxes are the masks'.
        vis = visib > 0
        assert not (vis & ~m).any()
        assert gi["px_count_visib"] == vis.sum()
        assert gi["px_count_valid"] == (m & (depth > 0)).sum()
        assert gi["visib_fract"] == pytest.approx(vis.sum() / gi["px_count_all"])
        assert gi["bbox_visib"] == box(vis)
        # bbox_obj and px_count_all are the whole silhouette's, off the image too.
        b, o = box(m), gi["bbox_obj"]
        assert o[0] <= b[0] and o[1] <= b[1]
        assert o[0] + o[2] >= b[0] + b[2] and o[1] + o[3] >= b[1] + b[3]
        inside = o[0] >= 0 and o[1] >= 0 and o[0] + o[2] <= w and o[1] + o[3] <= h
        assert gi["px_count_all"] == m.sum() if inside else gi["px_count_all"] > m.sum()
        truncated += not inside

        # Depth x depth_scale is the kinsim layout's depth in mm; mask_visib its object label.
        z, label = read_frame_pcd(kinsim / "samples" / (key + ".pcd"))
        assert np.array_equal(vis, label == 1)
        valid = np.isfinite(z)
        assert np.array_equal(depth > 0, valid)
        np.testing.assert_allclose(depth[valid] * camera["depth_scale"], z[valid] * 1000.0,
                                   atol=0.05 + 1e-3)
        seen += 1
    assert seen == len(MODELS) * len(AZIMUTHS) * len(DISTANCES)
    assert 0 < truncated < seen


def test_furniture_hides_part_of_the_object_in_the_room(folders):
    bop, kinsim = folders
    records = [json.loads(line) for line in (kinsim / "manifest.jsonl").read_text().splitlines()]
    room = {r["key"]: r["room"] for r in records if "room" in r}
    fractions = []
    for scene, im_id, key in images():
        entry = json.loads((bop / scene / "scene_gt_info.json").read_text())[str(im_id)][0]
        mask = png(bop / scene / ("mask/%06d_000000.png" % im_id)) > 0
        if key in room:  # the kinsim layout's count of the object's pixels without the room
            assert mask.sum() == room[key]["unoccluded_pixels"]
            fraction = entry["px_count_visib"] / mask.sum()
            assert fraction == pytest.approx(room[key]["visible_fraction"])
            fractions.append(fraction)
        else:
            assert entry["px_count_visib"] == mask.sum()
    assert len(fractions) == 8 and min(fractions) < 0.9


def test_camera_poses_match_the_kinsim_manifest(folders):
    bop, kinsim = folders
    records = {}
    for line in (kinsim / "manifest.jsonl").read_text().splitlines():
        r = json.loads(line)
        records[r["key"]] = r
    for scene, im_id, key in images():
        camera = json.loads((bop / scene / "scene_camera.json").read_text())[str(im_id)]
        pose = records[key]["camera_pose"]
        w, x, y, z = pose["orientation_wxyz"]
        R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                      [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                      [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
        position_mm = np.array(pose["position"]) * 1000.0
        np.testing.assert_allclose(np.array(camera["cam_R_w2c"]).reshape(3, 3), R.T, atol=1e-9)
        np.testing.assert_allclose(camera["cam_t_w2c"], -R.T @ position_mm, atol=1e-6)
        assert math.isclose(camera["depth_scale"], 0.1)


def test_unknown_format_is_a_usage_error(tmp_path):
    (tmp_path / "spec.yaml").write_text(SPEC)
    message = cli_error("dataset", tmp_path / "spec.yaml", "--out", tmp_path / "out",
                        "--format", "coco")
    assert "--format" in message
    assert not (tmp_path / "out").exists()
