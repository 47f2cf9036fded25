roboflow_scenario: 1
name: five_blocks
description: >
  Five 5 cm red blocks in varied places and turns. The idle left arm starts
  panned out to the left (shoulder pan 1.2 rad instead of the untucked 0.4):
  untucked, its gripper sits beside the block at the table's near left
  corner, where the right hand's approach pressed into it.
seed: 50
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.2
  # The untucked pose with the left shoulder pan at 1.2 rad (untucked: 0.4).
  arms: {left: [1.2, 1.0, 0.0, -2.05, 0.0, -0.1, 0.0], right: [-0.4, 1.0, 0.0, -2.05, 0.0, -0.1, 0.0]}
  head: [0.0, 0.0]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.18, 0.22], yaw: 0.0, size: [0.05, 0.05, 0.05], color: red}
    - {type: block, name: b2, surface: table_1, at: [-0.15, 0.02], yaw: 0.5, size: [0.05, 0.05, 0.05], color: red}
    - {type: block, name: b3, surface: table_1, at: [-0.06, 0.14], yaw: -0.7, size: [0.05, 0.05, 0.05], color: red}
    - {type: block, name: b4, surface: table_1, at: [0.08, -0.04], yaw: 1.2, size: [0.05, 0.05, 0.05], color: red}
    - {type: block, name: b5, surface: table_1, at: [0.03, 0.05], yaw: -0.2, size: [0.05, 0.05, 0.05], color: red}
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.35], size: [0.22, 0.30, 0.12], color: blue}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  b1: {at: [0.02, 0.02], yaw: 0.5}
  b2: {at: [0.02, 0.02], yaw: 0.5}
  b3: {at: [0.02, 0.02], yaw: 0.5}
  b4: {at: [0.02, 0.02], yaw: 0.5}
  b5: {at: [0.02, 0.02], yaw: 0.5}
goal:
  - {inside: [b1, bin]}
  - {inside: [b2, bin]}
  - {inside: [b3, bin]}
  - {inside: [b4, bin]}
  - {inside: [b5, bin]}
expect: {program: success, goal: pass}
limits: {sim_time: 400, transitions: 100}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
