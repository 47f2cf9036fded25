roboflow_scenario: 1
name: bin_out_of_reach
description: >
  The box at the far edge of the table, right of centre, out of the right arm's reach: put_block finds block and box but no IK solution for the steps over the box, so it is unreachable and the program fails.
seed: 80
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.2
  arms: untucked
  head: [0.0, 0.0]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.1, 0.05], yaw: 0.4, size: [0.05, 0.05, 0.05], color: red}
    - {type: box, name: bin, surface: table_1, at: [0.19, -0.25], size: [0.22, 0.30, 0.12], color: blue}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  b1: {at: [0.02, 0.02], yaw: 0.5}
goal:
  - {inside: [b1, bin]}
expect: {program: failure, goal: fail}
limits: {sim_time: 120, transitions: 20}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
