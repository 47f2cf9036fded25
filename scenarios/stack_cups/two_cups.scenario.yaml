roboflow_scenario: 1
name: two_cups
description: >
  Two white paper cups (7 cm rim, 10 cm tall) on the table: one put into the other, then nothing is left to stack.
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
    - {type: cup, name: c1, surface: table_1, at: [-0.12, 0.16], radius: 0.035, height: 0.10, color: white}
    - {type: cup, name: c2, surface: table_1, at: [-0.12, 0.0], radius: 0.035, height: 0.10, color: white}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  c1: {at: [0.02, 0.02]}
  c2: {at: [0.02, 0.02]}
goal:
  - {stack: [c1, c2]}
expect: {program: success, goal: pass}
limits: {sim_time: 300, transitions: 100}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
