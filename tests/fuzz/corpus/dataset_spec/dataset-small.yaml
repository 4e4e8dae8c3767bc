# A small labeled set for tests and quick looks: two instances of each of Caran's classes,
# 8 azimuths x 2 distances, QVGA; the training instances noise-free, the test ones with the
# Kinect noise model. 96 samples.
#   kinsim dataset scenes/dataset-small.yaml --out out/dataset-small
description: small labeled set (Caran's classes, 16 views each)
seed: 5
sensors: [kinect-qvga]
views:
  azimuths_deg: [0, 45, 90, 135, 180, 225, 270, 315]
  distances: [1.0, 2.0]
  sensor_height: 1.0
models:
  - {generator: chair, count: 1, first_seed: 0, split: train, noise: none}
  - {generator: table, count: 1, first_seed: 0, split: train, noise: none}
  - {generator: bookshelf, count: 1, first_seed: 0, split: train, noise: none}
  - {generator: chair, count: 1, first_seed: 1000, split: test, noise: kinect}
  - {generator: table, count: 1, first_seed: 1000, split: test, noise: kinect}
  - {generator: bookshelf, count: 1, first_seed: 1000, split: test, noise: kinect}
