roboflow_scenario: 1
name: one_cup
description: >
  One white paper cup and the blue box: nothing to stack, the cup goes into the box.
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
    - {type: cup, name: c1, surface: table_1, at: [-0.12, -0.04], radius: 0.035, height: 0.10, color: white}
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.3], size: [0.22, 0.30, 0.12], color: blue}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  c1: {at: [0.015, 0.015]}
goal:
  - {inside: [c1, bin]}
expect: {program: success, goal: pass}
limits: {sim_time: 300, transitions: 100}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
