roboflow_scenario: 1
name: wide_blocks
description: >
  A 7 cm and an 8 cm cube: they match (0.02-0.05 m off), but the hand, taught to come down at 57 degrees around a 5 cm block, does not get around them. Seed 0: it is stopped on the first cube before the close (obstructed at step 2) and both stay on the table. Seed 1: the 7 cm cube goes in, the 8 cm cube's grasp pose would put the elbow on the table (unreachable, no collision-free path). Either way put_block ends the program in failure and the goal fails.
seed: 40
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.2
  arms: untucked
  head: [0.0, 0.0]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: b7, surface: table_1, at: [-0.1, 0.1], yaw: 0.2, size: [0.07, 0.07, 0.07], color: red}
    - {type: block, name: b8, surface: table_1, at: [-0.05, -0.08], yaw: -0.3, size: [0.08, 0.08, 0.08], color: red}
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.35], size: [0.22, 0.30, 0.12], color: blue}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  b7: {at: [0.02, 0.02], yaw: 0.3}
  b8: {at: [0.02, 0.02], yaw: 0.3}
goal:
  - {inside: [b7, bin]}
  - {inside: [b8, bin]}
expect: {program: failure, goal: fail}
limits: {sim_time: 300, transitions: 60}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
