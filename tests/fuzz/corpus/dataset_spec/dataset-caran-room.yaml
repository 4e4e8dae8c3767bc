# Caran's test protocol in a furnished room: the 44 unseen test instances per class of
# scenes/dataset-caran.yaml (seeds 100000-100043, Kinect noise), each standing in a room with
# walls 4 m from it and 4 other pieces of furniture (their own seeds, never a dataset instance)
# placed around it, some between it and the farther cameras. 132 instances x 48 views = 6,336
# QVGA samples; train on scenes/dataset-caran.yaml's noise-free training instances.
#   kinsim dataset scenes/dataset-caran-room.yaml --out out/dataset-caran-room
description: Caran's test instances in a furnished room (walls, floor, other furniture)
seed: 2017
sensors: [kinect-qvga]
views:
  azimuths_deg: [0, 30, 45, 60, 90, 120, 135, 150, 180, 210, 225, 240, 270, 300, 315, 330]
  distances: [1.0, 2.0, 3.5]
  sensor_height: 1.0
room: {half_extent: 4.0, wall_height: 2.6, furniture: 4, first_seed: 1000000}
models:
  - {generator: chair, count: 44, first_seed: 100000, split: test, noise: kinect, room: true}
  - {generator: table, count: 44, first_seed: 100000, split: test, noise: kinect, room: true}
  - {generator: bookshelf, count: 44, first_seed: 100000, split: test, noise: kinect, room: true}
