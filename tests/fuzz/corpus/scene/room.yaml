# A furnished room (Caran's test setting): walls, floor, a table with chairs, a bookshelf and
# a textured crate, seen by a Kinect on a slowly panning robot.
description: furnished room, panning camera
sensor: kinect-vga
seed: 3
frames: 30
fps: 30
noise: none
camera:
  pose: {position: [0, 0, 1.1], look_at: [3, 0, 0.6]}
  trajectory:
    - {t: 0.0, position: [0, 0, 1.1], look_at: [3, -0.6, 0.6]}
    - {t: 1.0, position: [0, 0, 1.1], look_at: [3, 0.6, 0.6]}
objects:
  - {name: floor, class: floor, shape: {type: plane, size: [8, 8]}, pose: {position: [2, 0, 0]}, color: [150, 130, 110]}
  - {name: back_wall, class: wall, shape: {type: plane, size: [2.6, 6]}, pose: {position: [4, 0, 1.3], rotation_deg: [0, 90, 0]}, color: [225, 220, 205]}
  - {name: left_wall, class: wall, shape: {type: plane, size: [8, 2.6]}, pose: {position: [2, 3, 1.3], rotation_deg: [90, 0, 0]}, color: [215, 215, 200]}
  - {name: right_wall, class: wall, shape: {type: plane, size: [8, 2.6]}, pose: {position: [2, -3, 1.3], rotation_deg: [90, 0, 0]}, color: [215, 215, 200]}
  # Table: a top and four legs.
  - {name: table_top, class: table, shape: {type: box, size: [1.2, 0.8, 0.04]}, pose: {position: [2.6, -0.4, 0.74]}, color: [150, 100, 60]}
  - {name: table_leg_1, class: table, shape: {type: box, size: [0.05, 0.05, 0.72]}, pose: {position: [2.05, -0.75, 0.36]}, color: [110, 75, 45]}
  - {name: table_leg_2, class: table, shape: {type: box, size: [0.05, 0.05, 0.72]}, pose: {position: [3.15, -0.75, 0.36]}, color: [110, 75, 45]}
  - {name: table_leg_3, class: table, shape: {type: box, size: [0.05, 0.05, 0.72]}, pose: {position: [2.05, -0.05, 0.36]}, color: [110, 75, 45]}
  - {name: table_leg_4, class: table, shape: {type: box, size: [0.05, 0.05, 0.72]}, pose: {position: [3.15, -0.05, 0.36]}, color: [110, 75, 45]}
  # Chair in front of the table: seat, back, legs.
  - {name: chair_seat, class: chair, shape: {type: box, size: [0.45, 0.45, 0.04]}, pose: {position: [1.9, -0.4, 0.45], rotation_deg: [0, 0, 10]}, color: [60, 90, 150]}
  - {name: chair_back, class: chair, shape: {type: box, size: [0.04, 0.45, 0.45]}, pose: {position: [1.69, -0.44, 0.69], rotation_deg: [0, 0, 10]}, color: [60, 90, 150]}
  - {name: chair_leg_1, class: chair, shape: {type: cylinder, radius: 0.015, height: 0.43}, pose: {position: [1.72, -0.58, 0.215]}, color: [40, 40, 40]}
  - {name: chair_leg_2, class: chair, shape: {type: cylinder, radius: 0.015, height: 0.43}, pose: {position: [2.1, -0.6, 0.215]}, color: [40, 40, 40]}
  - {name: chair_leg_3, class: chair, shape: {type: cylinder, radius: 0.015, height: 0.43}, pose: {position: [1.7, -0.2, 0.215]}, color: [40, 40, 40]}
  - {name: chair_leg_4, class: chair, shape: {type: cylinder, radius: 0.015, height: 0.43}, pose: {position: [2.08, -0.22, 0.215]}, color: [40, 40, 40]}
  # Bookshelf against the left wall: sides, shelves, back.
  - {name: shelf_back, class: bookshelf, shape: {type: box, size: [0.9, 0.02, 1.8]}, pose: {position: [3.0, 2.95, 0.9]}, color: [170, 130, 90]}
  - {name: shelf_side_1, class: bookshelf, shape: {type: box, size: [0.02, 0.35, 1.8]}, pose: {position: [2.56, 2.78, 0.9]}, color: [170, 130, 90]}
  - {name: shelf_side_2, class: bookshelf, shape: {type: box, size: [0.02, 0.35, 1.8]}, pose: {position: [3.44, 2.78, 0.9]}, color: [170, 130, 90]}
  - {name: shelf_1, class: bookshelf, shape: {type: box, size: [0.86, 0.33, 0.02]}, pose: {position: [3.0, 2.78, 0.3]}, color: [170, 130, 90]}
  - {name: shelf_2, class: bookshelf, shape: {type: box, size: [0.86, 0.33, 0.02]}, pose: {position: [3.0, 2.78, 0.75]}, color: [170, 130, 90]}
  - {name: shelf_3, class: bookshelf, shape: {type: box, size: [0.86, 0.33, 0.02]}, pose: {position: [3.0, 2.78, 1.2]}, color: [170, 130, 90]}
  - {name: shelf_4, class: bookshelf, shape: {type: box, size: [0.86, 0.33, 0.02]}, pose: {position: [3.0, 2.78, 1.79]}, color: [170, 130, 90]}
  - {name: books, class: books, shape: {type: box, size: [0.6, 0.25, 0.25]}, pose: {position: [2.95, 2.8, 0.44]}, color: [160, 40, 40]}
  - {name: vase, class: vase, shape: {type: cone, radius: 0.08, height: 0.3}, pose: {position: [2.8, -0.5, 0.91]}, color: [230, 230, 240]}
  - {name: ball, class: sphere, shape: {type: sphere, radius: 0.12}, pose: {position: [1.6, 0.9, 0.12]}, color: [240, 200, 40]}
  # A textured glTF asset (0.4 m cube): colours come from its texture.
  - {name: crate, class: crate, mesh: ../meshes/assets/textured_crate.gltf, pose: {position: [2.3, 1.0, 0.2], rotation_deg: [0, 0, 25]}}
  - {name: crate_small, class: crate, mesh: ../meshes/assets/textured_crate.gltf, scale: 0.6, pose: {position: [2.35, 1.0, 0.52], rotation_deg: [0, 0, -10]}}
