"""`kinsim render --layout rosbag` read back with Debian's python3-rosbag, against the manifest and
against the kinsim layout's files of the same scene and seed: topics and counts, encodings and
sizes, camera info, the registered cloud point for point, the tf tree and the stamps."""

import json
import os

import numpy as np
import pytest
import rosbag
from PIL import Image

from conftest import cli_error, run_kinsim

FRAMES = 3
FPS = 15
# A turning camera and a moving ball, so every frame's poses differ; a wall narrower than the
# view, so some pixels have no return.
SCENE = """
sensor: kinect-qvga
fps: %d
frames: %d
seed: 5
noise: kinect
camera:
  trajectory:
    - {t: 0.0, position: [0, 0, 1], look_at: [3, 0, 1]}
    - {t: 1.0, position: [0, 0.2, 1.1], look_at: [3, 0.5, 0.8]}
objects:
  - {name: wall, shape: {type: plane, size: [2, 3]}, pose: {position: [3, 0, 1], rotation_deg: [0, 90, 0]}}
  - name: ball
    class: ball
    shape: {type: sphere, radius: 0.2}
    trajectory:
      - {t: 0.0, position: [2, -0.3, 1]}
      - {t: 1.0, position: [2, 0.3, 1]}
""" % (FPS, FRAMES)

PER_FRAME_TOPICS = {
    "/camera/depth/image_raw": "sensor_msgs/Image",
    "/camera/depth/camera_info": "sensor_msgs/CameraInfo",
    "/camera/rgb/image_color": "sensor_msgs/Image",
    "/camera/rgb/camera_info": "sensor_msgs/CameraInfo",
    "/camera/depth_registered/points": "sensor_msgs/PointCloud2",
    "/tf": "tf2_msgs/TFMessage",
    "/kinsim/labels/class": "sensor_msgs/Image",
    "/kinsim/labels/instance": "sensor_msgs/Image",
}


@pytest.fixture(scope="module")
def renders(tmp_path_factory):
    """The scene in the rosbag and the kinsim layouts: (bag folder, kinsim folder)."""
    root = tmp_path_factory.mktemp("rosbag")
    scene = root / "scene.yaml"
    scene.write_text(SCENE)
    out = {}
    for layout in ("rosbag", "kinsim"):
        out[layout] = root / layout
        run_kinsim("render", scene, "--out", out[layout], "--layout", layout, "--threads", 2,
                   "--no-preview")
    return out["rosbag"], out["kinsim"]


@pytest.fixture(scope="module")
def bag(renders):
    with rosbag.Bag(str(renders[0] / "sequence.bag")) as b:
        yield b


@pytest.fixture(scope="module")
def manifest(renders):
    return json.loads((renders[0] / "manifest.json").read_text())


def messages(bag, topic):
    return [(m, t) for _, m, t in bag.read_messages(topics=[topic])]


def read_pcd(path):
    """A binary PCD in the kinsim layout (x y z rgba label) as a structured array."""
    data = path.read_bytes()
    header, _, body = data.partition(b"DATA binary\n")
    assert b"FIELDS x y z rgba label\n" in header
    kind = np.dtype([("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("rgba", "<u4"), ("label", "<u4")])
    return np.frombuffer(body, dtype=kind)


def matrix(position, quaternion_xyzw):
    x, y, z, w = quaternion_xyzw
    m = np.eye(4)
    m[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                 [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                 [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    m[:3, 3] = position
    return m


def tf_matrix(t):
    r, p = t.transform.rotation, t.transform.translation
    return matrix([p.x, p.y, p.z], [r.x, r.y, r.z, r.w])


def pose_matrix(pose):
    w, x, y, z = pose["orientation_wxyz"]
    return matrix(pose["position"], [x, y, z, w])


def test_topics_and_counts(bag, manifest, renders):
    topics = bag.get_type_and_topic_info().topics
    assert set(topics) == set(PER_FRAME_TOPICS) | {"/tf_static"}
    for topic, kind in PER_FRAME_TOPICS.items():
        assert topics[topic].msg_type == kind
        assert topics[topic].message_count == FRAMES, topic
    assert topics["/tf_static"].message_count == 1
    assert sorted(manifest["rosbag"]["topics"]) == sorted(topics)
    # The bag is the layout's one file, listed with its hash.
    assert [f["path"] for f in manifest["files"]] == ["sequence.bag"]
    assert sorted(os.listdir(renders[0])) == ["manifest.json", "sequence.bag"]


def test_stamps_are_frame_over_fps(bag):
    for topic in PER_FRAME_TOPICS:
        for i, (m, t) in enumerate(messages(bag, topic)):
            stamp = m.transforms[0].header.stamp if topic == "/tf" else m.header.stamp
            assert stamp.to_nsec() == round(i * 1e9 / FPS), topic
            if topic != "/tf":
                assert m.header.seq == i
            # A bag holds no record at time 0: frame 0's is at 1 ns.
            assert t.to_nsec() == max(stamp.to_nsec(), 1)


def test_images_equal_the_kinsim_layouts_pngs(bag, manifest, renders):
    w, h = manifest["sensor"]["width"], manifest["sensor"]["height"]
    kinsim_dir = renders[1]
    images = {"/camera/depth/image_raw": ("16UC1", "depth", 2, "camera_depth_optical_frame"),
              "/kinsim/labels/class": ("16UC1", "labels/class", 2, "camera_depth_optical_frame"),
              "/kinsim/labels/instance": ("16UC1", "labels/instance", 2,
                                          "camera_depth_optical_frame"),
              "/camera/rgb/image_color": ("rgb8", "rgb", 3, "camera_rgb_optical_frame")}
    for topic, (encoding, folder, bytes_per_pixel, frame_id) in images.items():
        for i, (m, _) in enumerate(messages(bag, topic)):
            assert (m.encoding, m.width, m.height, m.step) == (encoding, w, h, w * bytes_per_pixel)
            assert m.is_bigendian == 0 and m.header.frame_id == frame_id
            png = np.asarray(Image.open(kinsim_dir / folder / ("%06d.png" % i)))
            kind = "<u2" if bytes_per_pixel == 2 else "u1"
            pixels = np.frombuffer(m.data, dtype=kind).reshape(png.shape)
            assert np.array_equal(pixels, png), (topic, i)


def test_camera_info_is_the_manifests_intrinsics(bag, manifest):
    s = manifest["sensor"]
    k = [s["fx"], 0, s["cx"], 0, s["fy"], s["cy"], 0, 0, 1]
    for topic, frame_id in (("/camera/depth/camera_info", "camera_depth_optical_frame"),
                            ("/camera/rgb/camera_info", "camera_rgb_optical_frame")):
        for m, _ in messages(bag, topic):
            assert (m.width, m.height) == (s["width"], s["height"])
            assert m.header.frame_id == frame_id
            assert m.distortion_model == "plumb_bob" and list(m.D) == [0.0] * 5
            assert list(m.K) == k
            assert list(m.R) == [1, 0, 0, 0, 1, 0, 0, 0, 1]
            assert list(m.P) == [s["fx"], 0, s["cx"], 0, 0, s["fy"], s["cy"], 0, 0, 0, 1, 0]


def test_points_equal_the_kinsim_layouts_pcd(bag, manifest, renders):
    w, h = manifest["sensor"]["width"], manifest["sensor"]["height"]
    point = np.dtype({"names": ["x", "y", "z", "rgb"], "formats": ["<f4", "<f4", "<f4", "<u4"],
                      "offsets": [0, 4, 8, 16], "itemsize": 32})
    for i, (m, _) in enumerate(messages(bag, "/camera/depth_registered/points")):
        assert (m.height, m.width, m.point_step, m.row_step) == (h, w, 32, 32 * w)
        assert [(f.name, f.offset, f.datatype, f.count) for f in m.fields] == [
            ("x", 0, 7, 1), ("y", 4, 7, 1), ("z", 8, 7, 1), ("rgb", 16, 7, 1)]
        assert m.is_dense is False and m.is_bigendian is False
        assert m.header.frame_id == "camera_rgb_optical_frame"
        cloud = np.frombuffer(m.data, dtype=point)
        pcd = read_pcd(renders[1] / "cloud" / ("%06d.pcd" % i))
        no_return = np.isnan(pcd["z"])
        assert 0 < no_return.sum() < no_return.size  # the wall leaves some pixels empty
        for axis in "xyz":
            assert np.array_equal(np.isnan(cloud[axis]), no_return)
            assert np.array_equal(cloud[axis][~no_return], pcd[axis][~no_return])
        # The packed colour has PCL's bits, the PCD's rgba word.
        assert np.array_equal(cloud["rgb"], pcd["rgba"])
        # One pixel by hand: its point lies on its ray at its depth.
        v, u = np.argwhere(~no_return.reshape(h, w))[0]
        p = cloud[v * w + u]
        s = manifest["sensor"]
        assert p["x"] == pytest.approx((u - s["cx"]) / s["fx"] * p["z"], rel=1e-5)
        assert p["y"] == pytest.approx((v - s["cy"]) / s["fy"] * p["z"], rel=1e-5)


def static_transforms(bag):
    (m, _), = messages(bag, "/tf_static")
    return {(t.header.frame_id, t.child_frame_id): tf_matrix(t) for t in m.transforms}


def test_static_frames_are_latched(bag):
    headers = {topic: header for topic, _, _, header in
               bag.read_messages(topics=["/tf_static", "/tf"], return_connection_header=True)}
    assert headers["/tf_static"]["latching"] == b"1"
    assert headers["/tf"].get("latching", b"0") == b"0"


def test_camera_frames_follow_rep103(bag):
    static = static_transforms(bag)
    assert set(static) == {("camera_link", "camera_depth_frame"),
                           ("camera_depth_frame", "camera_depth_optical_frame"),
                           ("camera_link", "camera_rgb_frame"),
                           ("camera_rgb_frame", "camera_rgb_optical_frame")}
    for optical in ("depth", "rgb"):
        link_from_optical = (static[("camera_link", "camera_%s_frame" % optical)] @
                             static[("camera_%s_frame" % optical, "camera_%s_optical_frame" %
                                     optical)])
        r = link_from_optical[:3, :3]
        # Optical z (forward) is the body's x, optical x (right) its -y, optical y (down) its -z.
        assert np.allclose(r, [[0, 0, 1], [-1, 0, 0], [0, -1, 0]], atol=1e-12)
        assert np.allclose(link_from_optical[:3, 3], 0)


def test_tf_is_the_manifests_poses(bag, manifest):
    static = static_transforms(bag)
    link_from_optical = (static[("camera_link", "camera_rgb_frame")] @
                         static[("camera_rgb_frame", "camera_rgb_optical_frame")])
    names = {o["instance_id"]: o["name"] for o in manifest["objects"]}
    tf = messages(bag, "/tf")
    assert len(tf) == len(manifest["frames"]) == FRAMES
    cameras = []
    for (m, _), frame in zip(tf, manifest["frames"]):
        by_child = {t.child_frame_id: t for t in m.transforms}
        assert {t.header.frame_id for t in m.transforms} == {"world"}
        assert set(by_child) == {"camera_link"} | set(names.values())
        world_from_optical = tf_matrix(by_child["camera_link"]) @ link_from_optical
        assert np.allclose(world_from_optical, pose_matrix(frame["camera"]), atol=1e-9)
        for o in frame["objects"]:
            assert np.allclose(tf_matrix(by_child[names[o["instance_id"]]]), pose_matrix(o),
                               atol=1e-9)
        cameras.append(world_from_optical)
    assert not np.allclose(cameras[0], cameras[-1])  # the camera turned: poses are per frame


def test_bad_layout_and_frame_names_are_one_line_errors(tmp_path):
    assert "--layout: expected kinsim, tum or rosbag, got 'bag'" in cli_error(
        "render", "--layout", "bag", "--frames", 1, "--out", tmp_path / "x")
    scene = tmp_path / "clash.yaml"
    scene.write_text(SCENE.replace("name: ball", "name: world"))
    out = tmp_path / "clash"
    message = cli_error("render", scene, "--layout", "rosbag", "--out", out)
    assert "object 'world'" in message and "tf frame" in message
    assert not out.exists()
