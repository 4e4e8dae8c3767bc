"""kinsim.datasets: a folder written by `kinsim dataset` as an indexable set of samples.

    ds = kinsim.datasets.open("out/dataset-small")
    len(ds); sample = ds[0]     # a dict of numpy arrays and the sample's metadata

A Dataset has __len__ and __getitem__ and nothing else torch needs, so it serves as a
torch.utils.data.Dataset as it is (torch itself is never imported here).
"""

import builtins
import json
import os

import numpy as np

from . import _kinsim

__all__ = ["Dataset", "open"]


def _pose(p):
    """A manifest pose (position, orientation_wxyz) as a (4, 4) float64 matrix."""
    w, x, y, z = p["orientation_wxyz"]
    n = w * w + x * x + y * y + z * z
    s = 2.0 / n if n > 0 else 0.0
    m = np.eye(4)
    m[:3, :3] = [
        [1 - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y)],
        [s * (x * y + w * z), 1 - s * (x * x + z * z), s * (y * z - w * x)],
        [s * (x * z - w * y), s * (y * z + w * x), 1 - s * (x * x + y * y)],
    ]
    m[:3, 3] = p["position"]
    return m


def _k(sensor):
    return np.array([[sensor["fx"], 0.0, sensor["cx"]],
                     [0.0, sensor["fy"], sensor["cy"]],
                     [0.0, 0.0, 1.0]])


class Dataset:
    """The samples of a dataset folder, in manifest order (optionally one split or sensor).

    ds[i] reads sample i's two PCD files and returns a dict:
      points        (H, W, 3) float32, optical frame, NaN = no return
      depth         (H, W) float32 metres (points' z), NaN = no return
      rgb           (H, W, 3) uint8
      labels        (H, W) uint16: 0 nothing, 1 the object, 2 the floor, 3.. walls, furniture
      object_points (N, 3) float32, the object's segmented points
      object_rgb    (N, 3) uint8
      K             (3, 3) float64
      camera_pose, object_pose, object_in_camera   (4, 4) float64
      and the manifest's fields: key, class, class_id, instance, instance_id, split, sensor,
      noise, noise_seed, source, view (dict), index, object_pixels, object_points_count.
    """

    def __init__(self, root, split=None, sensor=None, transform=None):
        self.root = os.fspath(root)
        self.transform = transform
        description = os.path.join(self.root, "dataset.json")
        if not os.path.isfile(description):
            raise FileNotFoundError(description + ": missing (not a kinsim dataset folder?)")
        with builtins.open(description, encoding="utf-8") as f:
            self.info = json.load(f)
        if self.info.get("layout", "kinsim") != "kinsim":
            raise ValueError("%s: a dataset in the %s layout, not kinsim's (its own readers, "
                             "e.g. bop_toolkit, read it)" % (description, self.info["layout"]))
        manifest = os.path.join(self.root, "manifest.jsonl")
        if not os.path.isfile(manifest):
            raise FileNotFoundError(
                manifest + ": missing (a sharded run: join its parts with kinsim dataset --merge "
                + self.root + ")")
        records = []
        with builtins.open(manifest, encoding="utf-8") as f:
            for n, line in enumerate(f, 1):
                if not line.strip():
                    continue
                try:
                    records.append(json.loads(line))
                except ValueError:
                    raise ValueError("%s:%d: malformed record" % (manifest, n)) from None
        if split is not None:
            records = [r for r in records if r.get("split") == split]
        if sensor is not None:
            records = [r for r in records if r.get("sensor") == sensor]
        self.records = records
        self.classes = [c["name"] for c in sorted(self.info.get("classes", []),
                                                  key=lambda c: c["id"])]
        self._sensors = {s["name"]: s for s in self.info.get("sensors", [])}

    def __len__(self):
        return len(self.records)

    def __getitem__(self, i):
        if not isinstance(i, (int, np.integer)):
            raise TypeError("dataset index must be an integer, not " + type(i).__name__)
        n = len(self.records)
        if i < -n or i >= n:
            raise IndexError("sample %d outside the dataset of %d samples" % (i, n))
        record = self.records[int(i) % n]
        files = [f["path"] for f in record["files"]]
        frame_file = next(p for p in files if not p.endswith(".object.pcd"))
        object_file = next((p for p in files if p.endswith(".object.pcd")), None)
        frame = _kinsim.core.read_pcd(os.path.join(self.root, frame_file))
        points = frame["points"]
        sample = {
            "points": points,
            "depth": np.ascontiguousarray(points[..., 2]),
            "rgb": frame["rgb"],
            "labels": frame["labels"].astype(np.uint16),
        }
        if object_file is not None:
            obj = _kinsim.core.read_pcd(os.path.join(self.root, object_file))
            sample["object_points"] = obj["points"]
            sample["object_rgb"] = obj.get("rgb", np.zeros(obj["points"].shape, np.uint8))
        sensor = self._sensors.get(record.get("sensor"))
        if sensor is not None:
            sample["K"] = _k(sensor)
        for name in ("camera_pose", "object_pose", "object_in_camera"):
            if name in record:
                sample[name] = _pose(record[name])
        for name, value in record.items():
            if name in ("files", "room", "camera_pose", "object_pose", "object_in_camera"):
                continue
            sample["object_points_count" if name == "object_points" else name] = value
        if self.transform is not None:
            sample = self.transform(sample)
        return sample

    def __repr__(self):
        return "<kinsim.datasets.Dataset %s: %d samples>" % (self.root, len(self))


def open(root, split=None, sensor=None, transform=None):  # noqa: A001 (the API's name)
    """The dataset folder `root` (as `kinsim dataset --out` wrote it); split and sensor keep
    only those samples; transform(sample) is applied to every sample returned."""
    return Dataset(root, split=split, sensor=sensor, transform=transform)
