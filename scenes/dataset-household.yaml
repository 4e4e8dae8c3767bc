# Household objects on the floor (box, can, bottle, mug, bowl), six instances each, seen by a
# VGA Kinect with its structured-light noise from 8 azimuths x 2 distances, camera 0.6 m up:
# the training set of a classifier for real tabletop frames, and six unseen instances of each
# class to test it on. 960 samples.
#   kinsim train scenes/dataset-household.yaml --out household.model
#   kinsim classify household.model tests/data/milk.pcd
description: household objects (box, can, bottle, mug, bowl; 16 noisy VGA views each)
seed: 12
sensors: [kinect-vga]
views:
  azimuths_deg: [0, 45, 90, 135, 180, 225, 270, 315]
  distances: [0.8, 1.2]
  sensor_height: 0.6
models:
  - {generator: box, count: 6, first_seed: 0, split: train, noise: kinect}
  - {generator: can, count: 6, first_seed: 0, split: train, noise: kinect}
  - {generator: bottle, count: 6, first_seed: 0, split: train, noise: kinect}
  - {generator: mug, count: 6, first_seed: 0, split: train, noise: kinect}
  - {generator: bowl, count: 6, first_seed: 0, split: train, noise: kinect}
  - {generator: box, count: 6, first_seed: 1000, split: test, noise: kinect}
  - {generator: can, count: 6, first_seed: 1000, split: test, noise: kinect}
  - {generator: bottle, count: 6, first_seed: 1000, split: test, noise: kinect}
  - {generator: mug, count: 6, first_seed: 1000, split: test, noise: kinect}
  - {generator: bowl, count: 6, first_seed: 1000, split: test, noise: kinect}
