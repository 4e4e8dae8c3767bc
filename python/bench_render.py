#!/usr/bin/env python3
"""The Python render loop against `kinsim bench render` on the same scene, sensor and threads.

    PYTHONPATH=build/python python3 python/bench_render.py --sensor kinect-vga --threads 2

Both time Simulator.render / SequenceRenderer::render alone (writers excluded), 3 warm-up
frames, then the median wall time per frame over --frames frames cycling through the scene's
frames, the clean sensor (noise none) and the Kinect model (the scene's noise, or kinect). The
Python loop is `f = sim.render(i % n)`; `kinsim bench render` runs the same frames in C++ (its
instanced strategy). The two are run alternately --rounds times; the ratio of the medians is
the binding's overhead.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "build", "python"))
import kinsim  # noqa: E402


def python_loop(scene, sensor, noise, threads, frames, warmup=3):
    sim = kinsim.Simulator(scene, sensor=sensor, noise=noise, threads=threads)
    n = len(sim)
    wall, cpu = [], []
    for i in range(warmup + frames):
        t0, c0 = time.perf_counter(), time.process_time()
        f = sim.render(i % n)
        t1, c1 = time.perf_counter(), time.process_time()
        if i >= warmup:
            wall.append(1000.0 * (t1 - t0))
            cpu.append(1000.0 * (c1 - c0))
    del f
    return statistics.median(wall), statistics.median(cpu)


def cli_bench(kinsim_binary, scene_file, sensor, threads, frames):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "bench.json")
        cmd = [kinsim_binary, "bench", "render", "--sensor", sensor, "--threads", str(threads),
               "--frames", str(frames), "--json", out]
        if scene_file:
            cmd += ["--scene", scene_file]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        with open(out) as f:
            r = json.load(f)["render"][sensor]["strategies"]["instanced"]
    return ((r["ms_per_frame"], r["cpu_ms_per_frame"]),
            (r["ms_per_frame_noise"], r["cpu_ms_per_frame_noise"]))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scene", help="scene YAML (default: the built-in default scene)")
    p.add_argument("--sensor", default="kinect-vga")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--frames", type=int, default=30)
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--kinsim", default=os.path.join(os.path.dirname(HERE), "build", "apps",
                                                    "kinsim", "kinsim"))
    a = p.parse_args()
    scene = kinsim.Scene.load(a.scene) if a.scene else kinsim.Scene.default()
    noise = scene.noise if scene.noise != "none" else "kinect"
    rows = {"none": ([], []), noise: ([], [])}
    for _ in range(a.rounds):
        clean, noisy = cli_bench(a.kinsim, a.scene, a.sensor, a.threads, a.frames)
        rows["none"][0].append(clean)
        rows[noise][0].append(noisy)
        rows["none"][1].append(python_loop(scene, a.sensor, "none", a.threads, a.frames))
        rows[noise][1].append(python_loop(scene, a.sensor, noise, a.threads, a.frames))
    print("%s, %s, %d threads, %d frames x %d rounds (median over the rounds of each round's "
          "median; cpu: process CPU time, all threads)" %
          (scene.file, a.sensor, a.threads, a.frames, a.rounds))
    print("%-8s %10s %10s %7s %10s %10s %7s" % ("noise", "kinsim ms", "python ms", "ratio",
                                              "kinsim cpu", "python cpu", "ratio"))
    for name, (cli, py) in rows.items():
        cw, cc = (statistics.median(x[k] for x in cli) for k in (0, 1))
        pw, pc = (statistics.median(x[k] for x in py) for k in (0, 1))
        print("%-8s %10.2f %10.2f %7.3f %10.2f %10.2f %7.3f" %
              (name, cw, pw, pw / cw, cc, pc, pc / cc))


if __name__ == "__main__":
    main()
