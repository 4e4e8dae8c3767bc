description: ball moving in front of a wall; box and cylinder static
sensor: kinect-vga
seed: 7
frames: 1
fps: 30
noise: kinect
camera:
  pose: {position: [0, 0, 1.0], look_at: [3, 0, 0.5], up: [0, 0, 1]}
objects:
  - name: "b
    class: box
