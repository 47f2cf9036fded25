roboflow_scenario: 1
name: four_cups
description: >
  Four cups: three puts end as one stack of four.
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
    - {type: cup, name: c1, surface: table_1, at: [-0.12, 0.17], radius: 0.035, height: 0.10, color: white}
    - {type: cup, name: c2, surface: table_1, at: [-0.12, 0.05], radius: 0.035, height: 0.10, color: white}
    - {type: cup, name: c3, surface: table_1, at: [-0.12, -0.07], radius: 0.035, height: 0.10, color: white}
    - {type: cup, name: c4, surface: table_1, at: [-0.12, -0.19], radius: 0.035, height: 0.10, color: white}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  c1: {at: [0.015, 0.015]}
  c2: {at: [0.015, 0.015]}
  c3: {at: [0.015, 0.015]}
  c4: {at: [0.015, 0.015]}
goal:
  - {stack: [c1, c2, c3, c4]}
expect: {program: success, goal: pass}
limits: {sim_time: 300, transitions: 100}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
