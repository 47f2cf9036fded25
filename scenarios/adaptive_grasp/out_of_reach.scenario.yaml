roboflow_scenario: 1
name: out_of_reach
description: >
  The cup at the far edge of the table, 0.92 m ahead: neither pick reaches it; the program ends in failure and the cup is not held.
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
    - {type: cup, name: c1, surface: table_1, at: [0.17, -0.1], radius: 0.035, height: 0.10, color: white}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  c1: {at: [0.02, 0.02]}
goal:
  - {held: c1}
expect: {program: failure, goal: fail}
limits: {sim_time: 120, transitions: 20}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
