roboflow_scenario: 1
name: cart_in_the_way
description: The robot starts 2 m in front of the table; a cart (an obstacle the static map does not have) is rolled into the straight way at 2 s, while the robot tucks its arms; the laser sees it and the robot drives around it, then puts the block into the box.
seed: 20
robot:
  base: [-2.0, 0.0, 0.0]
  torso: 0.2
  arms: untucked
  head: [0.0, 0.0]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.1, 0.05], yaw: 0.3, size: [0.05, 0.05, 0.05], color: red}
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.35], size: [0.22, 0.30, 0.12], color: blue}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  b1: {at: [0.03, 0.03], yaw: 0.8}
events:
  - {at_time: 2.0, place: {type: obstacle, name: cart, pos: [-1.0, 0.0], size: [0.4, 0.4, 0.9]}}
goal:
  - {inside: [b1, bin]}
expect: {program: success, goal: pass}
limits: {sim_time: 300, transitions: 100}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
