#!/usr/bin/env python3
"""Renders one frame of a scene and plots its depth, colours, class labels and normals.

    PYTHONPATH=build/python python3 examples/python/render_and_plot.py \
        --scene scenes/default.yaml --frame 10 --out frame.png
"""

import argparse

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import kinsim  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scene", help="scene YAML (default: the built-in default scene)")
    p.add_argument("--sensor", default="kinect-vga", help="kinect-vga or kinect-qvga")
    p.add_argument("--noise", default="kinect", help="none, kinect, kinect-fast, kinect-white")
    p.add_argument("--frame", type=int, default=0)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--out", default="frame.png", help="the PNG to write")
    a = p.parse_args()

    scene = kinsim.Scene.load(a.scene) if a.scene else kinsim.Scene.default()
    sim = kinsim.Simulator(scene, sensor=a.sensor, noise=a.noise, seed=a.seed)
    f = sim.render(a.frame)
    normals = kinsim.core.normals(f.points, radius=0.03)

    fig, ax = plt.subplots(2, 2, figsize=(10, 7.5))
    im = ax[0, 0].imshow(f.depth, cmap="viridis")  # NaN (no return) stays blank
    fig.colorbar(im, ax=ax[0, 0], label="depth (m)")
    ax[0, 0].set_title("depth, %s noise" % sim.noise)
    ax[0, 1].imshow(f.rgb)
    ax[0, 1].set_title("colour")
    ax[1, 0].imshow(f.class_ids, cmap="tab10", vmin=0, vmax=10, interpolation="nearest")
    ax[1, 0].set_title("classes: " + ", ".join(sim.classes))
    ax[1, 1].imshow(np.nan_to_num((1 - normals) / 2, nan=1.0))
    ax[1, 1].set_title("normals (r = 3 cm)")
    for a_ in ax.flat:
        a_.set_axis_off()
    fig.suptitle("%s, frame %d" % (sim.file, f.index))
    fig.tight_layout()
    fig.savefig(a.out, dpi=80)
    print("wrote", a.out)


if __name__ == "__main__":
    main()
