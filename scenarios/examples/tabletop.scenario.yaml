roboflow_scenario: 1
name: tabletop
description: >
  The PR2 in front of one table with three blocks, an open box, two paper
  cups and a bottle. The basic manipulation scene.
seed: 0
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.2
  arms: untucked
  head: [0.0, 0.75]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.85, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.12, 0.10], yaw: 0.3, size: [0.05, 0.05, 0.05], color: red}
    - {type: block, name: b2, surface: table_1, at: [-0.05, 0.25], yaw: -0.2, size: [0.05, 0.05, 0.05], color: green}
    - {type: block, name: b3, surface: table_1, at: [0.05, 0.02], yaw: 0.8, size: [0.05, 0.05, 0.05], color: yellow}
    - {type: box, name: bin, surface: table_1, at: [0.02, -0.32], size: [0.22, 0.30, 0.12], color: blue}
    - {type: cup, name: c1, surface: table_1, at: [-0.10, -0.08], radius: 0.04, height: 0.10, color: white}
    - {type: cup, name: c2, surface: table_1, at: [0.15, 0.30], radius: 0.04, height: 0.10, color: orange}
    - {type: bottle, name: bottle, surface: table_1, at: [0.18, 0.12], radius: 0.033, height: 0.22, color: green}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  b1: {at: [0.03, 0.03], yaw: 0.5}
  b2: {at: [0.03, 0.03], yaw: 0.5}
  b3: {at: [0.03, 0.03], yaw: 0.5}
goal:
  - {inside: [b1, bin]}
cameras:
  - {name: overview, pos: [2.1, -1.5, 1.8], lookat: [0.7, 0.0, 0.7]}
