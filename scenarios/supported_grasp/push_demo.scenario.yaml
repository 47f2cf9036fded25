roboflow_scenario: 1
name: push_demo
description: >
  The teacher's scene for the left push: the same bottle (3.5 cm radius,
  20 cm tall) 0.6 m ahead and 32 cm to the robot's left, where a push is
  needed, so that the recorded joints (the replay's IK seeds) are those of
  an arm reaching out to the left.
seed: 80
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.2
  arms: untucked
  head: [0.0, 0.0]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: bottle, name: bottle, surface: table_1, at: [-0.15, 0.32], radius: 0.035, height: 0.2, color: green}
locations:
  table_1: [0.0, 0.0, 0.0]
goal:
  - {upright: bottle}
limits: {sim_time: 60, transitions: 20}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
