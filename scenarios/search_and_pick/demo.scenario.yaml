roboflow_scenario: 1
name: search_demo
description: >
  The demonstration scene of search_and_pick: two red 5 cm blocks on a
  1.6 m wide table, b1 straight ahead of the robot (seen by the first look,
  picked with the right arm) and b2 far to its left (seen only with the head
  turned left, picked with the left arm). The teacher picks both
  (demo.demo.yaml), which records the two pick actions.
seed: 0
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.2
  arms: untucked
  head: [0.0, 0.0]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.6, 0.74]}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.12, 0.0], size: [0.05, 0.05, 0.05], color: red}
    - {type: block, name: b2, surface: table_1, at: [-0.08, 0.68], size: [0.05, 0.05, 0.05], color: red}
locations:
  place_1: [0.0, 0.0, 0.0]
goal:
  - {held: b1}
  - {held: b2}
limits: {sim_time: 120, transitions: 20}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
