# KTH's case: household-sized objects on a table, seen from above and in front, as a robot
# at the table would see them.
description: objects on a table
sensor: kinect-vga
seed: 11
frames: 1
fps: 30
noise: none
camera:
  pose: {position: [0, 0, 1.3], look_at: [1.0, 0, 0.75], up: [0, 0, 1]}
objects:
  - {name: floor, class: floor, shape: {type: plane, size: [6, 6]}, color: [140, 130, 120]}
  - {name: back_wall, class: wall, shape: {type: plane, size: [3, 6]},
     pose: {position: [2.5, 0, 1.5], rotation_deg: [0, 90, 0]}, color: [220, 220, 210]}
  - {name: table_top, class: table, shape: {type: box, size: [0.8, 1.2, 0.04]},
     pose: {position: [1.1, 0, 0.72]}, color: [160, 110, 70]}
  - {name: leg_1, class: table, shape: {type: cylinder, radius: 0.025, height: 0.7},
     pose: {position: [0.75, -0.55, 0.35]}, color: [90, 60, 40]}
  - {name: leg_2, class: table, shape: {type: cylinder, radius: 0.025, height: 0.7},
     pose: {position: [0.75, 0.55, 0.35]}, color: [90, 60, 40]}
  - {name: leg_3, class: table, shape: {type: cylinder, radius: 0.025, height: 0.7},
     pose: {position: [1.45, -0.55, 0.35]}, color: [90, 60, 40]}
  - {name: leg_4, class: table, shape: {type: cylinder, radius: 0.025, height: 0.7},
     pose: {position: [1.45, 0.55, 0.35]}, color: [90, 60, 40]}
  - {name: mug, class: mug, shape: {type: cylinder, radius: 0.04, height: 0.1},
     pose: {position: [1.0, -0.2, 0.79]}, color: [230, 230, 240]}
  - {name: cereal, class: box, shape: {type: box, size: [0.07, 0.19, 0.28]},
     pose: {position: [1.25, 0.1, 0.88], rotation_deg: [0, 0, -20]}, color: [200, 170, 40]}
  - {name: orange, class: sphere, shape: {type: sphere, radius: 0.04},
     pose: {position: [0.95, 0.25, 0.78]}, color: [240, 140, 20]}
  - {name: funnel, class: cone, shape: {type: cone, radius: 0.06, height: 0.12},
     pose: {position: [1.2, -0.35, 0.8]}, color: [200, 40, 40]}
  - {name: ring, class: torus, shape: {type: torus, major_radius: 0.06, minor_radius: 0.02},
     pose: {position: [0.9, 0.0, 0.76]}, color: [40, 160, 200]}
