roboflow_scenario: 1
name: big_block
description: >
  One 15 cm red block: 0.17 m from the demonstrated block's dims, beyond the default 0.075 m threshold, so put_block does not match it. The program ends with success (not_found) and the block stays on the table: the goal fails.
seed: 70
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.2
  arms: untucked
  head: [0.0, 0.0]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: big, surface: table_1, at: [-0.1, 0.1], yaw: 0.3, size: [0.15, 0.15, 0.15], color: red}
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.35], size: [0.22, 0.30, 0.12], color: blue}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  big: {at: [0.02, 0.02], yaw: 0.5}
goal:
  - {inside: [big, bin]}
expect: {program: success, goal: fail}
limits: {sim_time: 120, transitions: 20}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
