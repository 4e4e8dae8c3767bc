#!/usr/bin/env python3
"""Adds the Kinect v1 noise to a 16-bit depth PNG (millimetres, 0 = no return).

    PYTHONPATH=build/python python3 examples/python/noise_depth_png.py clean.png noisy.png \
        --fx 580 --fy 580

Without intrinsics the Kinect's are taken, scaled to the image's width (580 px at 640).
"""

import argparse

import numpy as np
from PIL import Image

import kinsim


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("input", help="16-bit depth PNG in millimetres")
    p.add_argument("output", help="the noisy 16-bit PNG to write")
    p.add_argument("--fx", type=float)
    p.add_argument("--fy", type=float)
    p.add_argument("--cx", type=float)
    p.add_argument("--cy", type=float)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--profile", help="kinect (default), kinect-fast, kinect-white or a profile")
    a = p.parse_args()

    mm = np.array(Image.open(a.input))
    if mm.ndim != 2:
        raise SystemExit("%s: not a single-channel depth image" % a.input)
    h, w = mm.shape
    fx = a.fx or 580.0 * w / 640
    K = np.array([[fx, 0, a.cx if a.cx is not None else (w - 1) / 2],
                  [0, a.fy or fx, a.cy if a.cy is not None else (h - 1) / 2],
                  [0, 0, 1]])
    depth = np.where(mm > 0, mm / 1000.0, np.nan).astype(np.float32)
    noisy = kinsim.kinect_noise(depth, K, seed=a.seed, profile=a.profile)
    out = np.where(np.isfinite(noisy), np.round(noisy * 1000), 0).astype(np.uint16)
    Image.fromarray(out).save(a.output)
    both = np.isfinite(depth) & np.isfinite(noisy)
    print("wrote %s: %.1f%% of the returns kept, error sigma %.1f mm" %
          (a.output, 100.0 * np.isfinite(noisy).sum() / max(1, np.isfinite(depth).sum()),
           1000 * np.std(noisy[both] - depth[both])))


if __name__ == "__main__":
    main()
