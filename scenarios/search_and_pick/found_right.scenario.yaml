roboflow_scenario: 1
name: found_right
description: >
  The block far to the robot's right (y -0.70 m, out of the first look's
  view): the looks ahead and left do not find it, the look right does, and
  the right arm picks it. A bottle stands ahead and must stay upright where
  it was.
seed: 120
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.2
  # The untucked arms swung out (shoulder pan ±1.2): untucked, the grippers
  # hide 0.45 < |y| < 0.65 m of the table from the head camera (README.md).
  arms: {left: [1.2, 1.0, 0.0, -2.05, 0.0, -0.1, 0.0], right: [-1.2, 1.0, 0.0, -2.05, 0.0, -0.1, 0.0]}
  head: [0.0, 0.0]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.6, 0.74]}
    - {type: table, name: table_2, pos: [-1.0, 1.55], size: [1.6, 0.6, 0.74]}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.16, -0.70], size: [0.05, 0.05, 0.05], color: red}
    - {type: bottle, name: bottle, surface: table_1, at: [0.05, 0.1], radius: 0.035, height: 0.2, color: green}
locations:
  place_1: [0.0, 0.0, 0.0]
  place_2: [-1.0, 0.8, 1.5708]
randomize:
  b1: {at: [0.02, 0.02], yaw: 0.5}
goal:
  - {held: b1}
  - {upright: bottle}
  - {not_moved: bottle}
expect: {program: success, goal: pass}
limits: {sim_time: 300, transitions: 40}
cameras:
  - {name: overview, pos: [2.4, -1.3, 2.6], lookat: [0.0, 0.4, 0.5]}
