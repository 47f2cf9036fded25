roboflow_scenario: 1
name: demo
description: >
  The demonstration scene: the standard tabletop layout with one 5 cm red
  block and the blue box. The teacher shows the robot how to put the block
  into the box (demo.demo.yaml).
seed: 0
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.2
  arms: untucked
  head: [0.0, 0.0]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.12, 0.08], yaw: 0.0, size: [0.05, 0.05, 0.05], color: red}
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.35], size: [0.22, 0.30, 0.12], color: blue}
locations:
  table_1: [0.0, 0.0, 0.0]
goal:
  - {inside: [b1, bin]}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
