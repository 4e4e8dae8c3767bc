# The Slurm integration test's dataset: 16 samples, a noisy chair and a clean bookshelf.
description: slurm array test set
seed: 9
views: {azimuths_deg: [0, 90, 180, 270], distances: [1.5, 3.0]}
models:
  - {generator: chair, first_seed: 21, noise: kinect}
  - {generator: bookshelf, first_seed: 22}
