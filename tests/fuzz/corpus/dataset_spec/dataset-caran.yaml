# Caran et al.'s protocol on generated furniture: every instance seen from 16 azimuths
# (0, 30, 45, 60, 90, 120, 135, 150, 180, 210, 225, 240, 270, 300, 315, 330 degrees) x 3
# distances (1, 2, 3.5 m), the camera at sensor height looking at the object standing on a
# floor. Training instances (seeds 0-199 of each class) are noise-free, test instances (seeds
# 100000-100043, never seen in training) carry the Kinect noise model: Caran's train-clean /
# test-noisy split. 732 instances x 48 views = 35,136 QVGA samples (Caran rendered 35,200).
#   kinsim dataset scenes/dataset-caran.yaml --out out/dataset-caran
# Add kinect-vga to `sensors` for both resolutions (twice the samples, four times the bytes).
description: Caran's protocol (chair, table, bookshelf; 16 azimuths x 3 distances)
seed: 2016
sensors: [kinect-qvga]
views:
  azimuths_deg: [0, 30, 45, 60, 90, 120, 135, 150, 180, 210, 225, 240, 270, 300, 315, 330]
  distances: [1.0, 2.0, 3.5]
  sensor_height: 1.0
models:
  - {generator: chair, count: 200, first_seed: 0, split: train, noise: none}
  - {generator: table, count: 200, first_seed: 0, split: train, noise: none}
  - {generator: bookshelf, count: 200, first_seed: 0, split: train, noise: none}
  - {generator: chair, count: 44, first_seed: 100000, split: test, noise: kinect}
  - {generator: table, count: 44, first_seed: 100000, split: test, noise: kinect}
  - {generator: bookshelf, count: 44, first_seed: 100000, split: test, noise: kinect}
