roboflow_scenario: 1
name: out_of_reach
description: >
  The bottle at the far edge, 1.0 m ahead and 30 cm to the left: the right pick is unreachable (its first pose missed by 5 cm), so is the left push (its first pose missed by 5.8-7.5 cm): the program fails; the bottle stands where it was, not held.
seed: 90
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.2
  arms: untucked
  head: [0.0, 0.0]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: bottle, name: bottle, surface: table_1, at: [0.25, 0.3], radius: 0.035, height: 0.2, color: green}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  bottle: {at: [0.01, 0.01]}
goal:
  - {held: bottle}
  - {upright: bottle}
expect: {program: failure, goal: fail}
limits: {sim_time: 120, transitions: 20}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
