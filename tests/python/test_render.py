"""kinsim.Simulator and kinsim.Frame: shapes, dtypes, and the same frame as `kinsim render`."""

import threading

import numpy as np
from PIL import Image

import kinsim
from conftest import DEFAULT_SCENE


def simulator(**kw):
    args = dict(sensor="kinect-qvga", noise="kinect", seed=1, threads=2, frames=2)
    args.update(kw)
    return kinsim.Simulator(kinsim.Scene.load(DEFAULT_SCENE), **args)


def test_shapes_and_dtypes():
    sim = simulator()
    assert len(sim) == 2 and sim.width == 320 and sim.height == 240
    f = sim.render(0)
    H, W = 240, 320
    for name, shape, dtype in [("depth", (H, W), np.float32), ("gt_depth", (H, W), np.float32),
                               ("points", (H, W, 3), np.float32),
                               ("normals", (H, W, 3), np.float32), ("rgb", (H, W, 3), np.uint8),
                               ("class_ids", (H, W), np.uint16),
                               ("instance_ids", (H, W), np.uint16), ("motion", (H, W), np.uint8),
                               ("K", (3, 3), np.float64), ("camera_pose", (4, 4), np.float64)]:
        a = getattr(f, name)
        assert a.shape == shape and a.dtype == dtype, name
    # NaN where no return, in depth and points alike; points' z is the depth.
    valid = np.isfinite(f.depth)
    assert 0.5 < valid.mean() < 1.0
    assert np.array_equal(valid, np.isfinite(f.points).all(axis=2))
    assert np.array_equal(f.points[..., 2][valid], f.depth[valid])
    np.testing.assert_array_equal(f.K, [[290, 0, 159.5], [0, 290, 119.5], [0, 0, 1]])
    assert [o["name"] for o in f.objects] == ["floor", "wall", "box", "cylinder", "ball"]
    assert [o["class"] for o in f.objects] == ["floor", "wall", "box", "cylinder", "sphere"]
    assert f.objects[4]["pose"].shape == (4, 4)
    assert sim.classes == ["floor", "wall", "box", "cylinder", "sphere"]
    assert set(np.unique(f.class_ids)) <= set(range(len(sim.classes) + 1))


def test_equals_the_cli_render(cli_render):
    sim = simulator()
    for i in range(2):
        f = sim.render(i)
        pcd = kinsim.core.read_pcd(cli_render / "cloud" / ("%06d.pcd" % i))
        assert np.array_equal(f.points, pcd["points"], equal_nan=True)
        assert np.array_equal(f.rgb, pcd["rgb"])
        assert np.array_equal(f.instance_ids, pcd["labels"])
        depth_mm = np.array(Image.open(cli_render / "depth" / ("%06d.png" % i)))
        mm = np.where(np.isfinite(f.depth), np.round(f.depth * 1000), 0)
        assert np.array_equal(mm, depth_mm)
        classes = np.array(Image.open(cli_render / "labels" / "class" / ("%06d.png" % i)))
        assert np.array_equal(f.class_ids, classes)
        motion = np.array(Image.open(cli_render / "motion" / ("%06d.png" % i)))
        assert np.array_equal(f.motion, motion)
    assert f.motion.any()  # the ball rolls between frames 0 and 1


def test_arrays_are_views_and_outlive_the_frame():
    sim = simulator()
    f = sim.render(0)
    a, b = f.depth, f.depth
    assert not a.flags.owndata and np.shares_memory(a, b)
    assert np.shares_memory(f.points[..., 2], f.points)
    kept = f.depth
    copy = kept.copy()
    del f, a, b
    sim.render(1)  # may not reuse buffers that a view still holds
    assert np.array_equal(kept, copy, equal_nan=True)


def test_independent_of_threads_and_order():
    one = simulator(threads=1).render(1).depth.copy()
    sim = simulator(threads=2)
    assert np.array_equal(sim.render(1).depth, one, equal_nan=True)
    sim.render(0)
    assert np.array_equal(sim.render(1).depth, one, equal_nan=True)


def test_renders_with_the_gil_released():
    sim = simulator(noise="kinect")
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(1)

    t = threading.Thread(target=count)
    t.start()
    try:
        before = len(ticks)
        sim.render(0)
        during = len(ticks) - before
    finally:
        done.set()
        t.join()
    assert during > 100


def test_default_scene_and_iteration():
    scene = kinsim.Scene.default()
    assert scene.sensor == "kinect-vga" and scene.frames == 30 and scene.noise == "kinect"
    sim = kinsim.Simulator(scene, sensor="kinect-qvga", noise="none", frames=3, threads=2)
    frames = [f.index for f in sim]
    assert frames == [0, 1, 2]
    f = sim.render(2)
    assert np.array_equal(f.depth, f.gt_depth, equal_nan=True)
