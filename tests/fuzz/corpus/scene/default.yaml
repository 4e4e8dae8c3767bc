# The default kinsim scene (Bedkowski's case): a ball rolls across in front of a wall, with a
# box and a cylinder standing still on the floor. Compiled into the kinsim binary, so
# `kinsim render` works with no scene file at all.
description: ball moving in front of a wall; box and cylinder static
sensor: kinect-vga
seed: 7
frames: 30
fps: 30
noise: kinect
camera:
  pose: {position: [0, 0, 1.0], look_at: [3, 0, 0.5], up: [0, 0, 1]}
objects:
  - name: floor
    class: floor
    shape: {type: plane, size: [8, 8]}
    color: [150, 140, 120]
  - name: wall
    class: wall
    shape: {type: plane, size: [3, 6]}
    pose: {position: [3, 0, 1.5], rotation_deg: [0, 90, 0]}
    color: [210, 210, 200]
  - name: box
    class: box
    shape: {type: box, size: [0.4, 0.4, 0.4]}
    pose: {position: [2.2, 0.6, 0.2], rotation_deg: [0, 0, 30]}
    color: [60, 120, 200]
  - name: cylinder
    class: cylinder
    shape: {type: cylinder, radius: 0.15, height: 0.6}
    pose: {position: [2.0, -0.7, 0.3]}
    color: [90, 170, 80]
  - name: ball
    class: sphere
    shape: {type: sphere, radius: 0.15}
    color: [220, 60, 50]
    trajectory:
      - {t: 0.0, position: [1.5, -0.5, 0.15]}
      - {t: 1.0, position: [1.5, 0.5, 0.15]}
