description: broken
seed: 5
sensors: [kinect-qvga]
views: {azimuths_deg: [0, 90], distances: [1.0]}
models:
  - {mesh: box.obj, name: '..', class: box}
