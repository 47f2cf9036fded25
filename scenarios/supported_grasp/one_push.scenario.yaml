roboflow_scenario: 1
name: one_push
description: >
  The bottle 50 cm left of the robot's centre line (+-1 cm), beyond the right arm's reach (the pick is unreachable left of about 47 cm): one left push moves it about 10 cm to the right, where the right pick holds it. Goal: the bottle held and upright.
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
    - {type: bottle, name: bottle, surface: table_1, at: [-0.15, 0.5], radius: 0.035, height: 0.2, color: green}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  bottle: {at: [0.01, 0.01]}
goal:
  - {held: bottle}
  - {upright: bottle}
expect: {program: success, goal: pass}
limits: {sim_time: 120, transitions: 20}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
