"""kinsim: a virtual Kinect v1 and point-cloud perception core, from Python.

    import kinsim
    sim = kinsim.Simulator(kinsim.Scene.load("scenes/default.yaml"), sensor="kinect-vga")
    f = sim.render(0)          # f.depth (H, W) float32 metres, NaN = no return
    n = kinsim.core.normals(f.points, radius=0.03)

Every function and class, with its array shapes and dtypes: docs/python.md.
"""

import sys as _sys

from ._kinsim import Frame, Scene, Simulator, __version__, core, kinect_noise
from . import datasets

# `import kinsim.core` as well as `kinsim.core`.
_sys.modules[__name__ + ".core"] = core


def _frames(self):
    """Frames 0 .. len(self) - 1, rendered one after the other."""
    for i in range(len(self)):
        yield self.render(i)


Simulator.__iter__ = _frames

__all__ = ["Frame", "Scene", "Simulator", "core", "datasets", "kinect_noise", "__version__"]
