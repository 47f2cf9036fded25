roboflow_scenario: 1
name: three_cups
description: >
  Three cups: two puts make one stack, then the stack goes into the box (the box 6 cm farther right than in the other two, to make room for the row of three).
  The row is 13 cm apart (y +0.13, 0.0, -0.13): at 15 cm (+0.16, +0.01, -0.14) a stack of three that ended at an end of the row missed (the put's descent obstructed at the right end; perception split the stack at the left end; cups_in_box README).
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
    - {type: cup, name: c1, surface: table_1, at: [-0.12, 0.13], radius: 0.035, height: 0.10, color: white}
    - {type: cup, name: c2, surface: table_1, at: [-0.12, 0.0], radius: 0.035, height: 0.10, color: white}
    - {type: cup, name: c3, surface: table_1, at: [-0.12, -0.13], radius: 0.035, height: 0.10, color: white}
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.36], size: [0.22, 0.30, 0.12], color: blue}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  c1: {at: [0.015, 0.015]}
  c2: {at: [0.015, 0.015]}
  c3: {at: [0.015, 0.015]}
goal:
  - {inside: [c1, bin]}
  - {inside: [c2, bin]}
  - {inside: [c3, bin]}
expect: {program: success, goal: pass}
limits: {sim_time: 300, transitions: 100}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
