roboflow_scenario: 1
name: two_table_room
description: >
  Two rooms joined by a corridor: table_1 in the west room, where the PR2
  starts, table_2 in the east room. Walls all around; the corridor is 2 m
  long and 1.2 m wide (the PR2's base is 0.67 m). For navigation between
  tables.
seed: 0
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.2
  arms: tucked
  head: [0.0, 0.5]
world:
  furniture:
    # outer walls: the building spans x -1.5..6.5, y -3..3
    - {type: wall, name: wall_south, from: [-1.5, -3.0], to: [6.5, -3.0], height: 1.0}
    - {type: wall, name: wall_north, from: [-1.5, 3.0], to: [6.5, 3.0], height: 1.0}
    - {type: wall, name: wall_west, from: [-1.5, -3.0], to: [-1.5, 3.0], height: 1.0}
    - {type: wall, name: wall_east, from: [6.5, -3.0], to: [6.5, 3.0], height: 1.0}
    # the west room ends at x = 2, the east room starts at x = 4 ...
    - {type: wall, name: west_room_south, from: [2.0, -3.0], to: [2.0, -0.6], height: 1.0}
    - {type: wall, name: west_room_north, from: [2.0, 0.6], to: [2.0, 3.0], height: 1.0}
    - {type: wall, name: east_room_south, from: [4.0, -3.0], to: [4.0, -0.6], height: 1.0}
    - {type: wall, name: east_room_north, from: [4.0, 0.6], to: [4.0, 3.0], height: 1.0}
    # ... and the corridor between them is y -0.6..0.6
    - {type: wall, name: corridor_south, from: [2.0, -0.6], to: [4.0, -0.6], height: 1.0}
    - {type: wall, name: corridor_north, from: [2.0, 0.6], to: [4.0, 0.6], height: 1.0}
    - {type: table, name: table_1, pos: [0.6, -1.9], yaw: 1.5708, size: [0.6, 1.2, 0.74]}
    - {type: table, name: table_2, pos: [5.5, 1.2], size: [0.6, 1.2, 0.74]}
    - {type: obstacle, name: chair, pos: [-0.6, 1.8], size: [0.45, 0.45, 0.9]}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.05, 0.1], yaw: 0.2, size: [0.05, 0.05, 0.05], color: red}
    - {type: block, name: b2, surface: table_1, at: [0.05, -0.15], size: [0.05, 0.05, 0.05], color: blue}
    - {type: box, name: bin, surface: table_2, at: [0.0, 0.2], size: [0.22, 0.30, 0.12], color: blue}
locations:
  start: [0.0, 0.0, 0.0]
  table_1: [0.6, -1.0, -1.5708]
  corridor_west: [1.4, 0.0, 0.0]
  corridor_east: [4.6, 0.0, 0.0]
  table_2: [4.7, 1.2, 0.0]
goal:
  - {inside: [b1, bin]}
cameras:
  - {name: overview, pos: [2.5, -6.0, 7.0], lookat: [2.5, 0.0, 0.0]}
