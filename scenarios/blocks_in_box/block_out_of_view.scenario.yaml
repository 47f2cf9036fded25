roboflow_scenario: 1
name: block_out_of_view
description: >
  A block at the left end of the table, outside the head camera's view when it looks down straight ahead: the robot does not perceive it, put_block is not_found, the program ends with success and the goal fails.
seed: 90
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.2
  arms: untucked
  head: [0.0, 0.0]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.2, 0.55], yaw: 0.3, size: [0.05, 0.05, 0.05], color: red}
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.35], size: [0.22, 0.30, 0.12], color: blue}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  b1: {at: [0.02, 0.02], yaw: 0.3}
goal:
  - {inside: [b1, bin]}
expect: {program: success, goal: fail}
limits: {sim_time: 120, transitions: 20}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
