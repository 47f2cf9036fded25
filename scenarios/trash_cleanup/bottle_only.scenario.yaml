roboflow_scenario: 1
name: bottle_only
description: >
  No cups anywhere; a bottle stands on table_2. It is no cup (the action's landmark does not match it): the program must neither throw it away nor knock it over, also while the arms untuck on arrival.
seed: 0
robot:
  base: [-1.0, 0.0, 0.0]
  torso: 0.2
  arms: untucked
  head: [0.0, 0.0]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 0.8, 0.74]}
    - {type: trash_can, name: trash_1, pos: [0.33, -0.62], size: [0.3, 0.3, 0.45], color: [0.3, 0.3, 0.32]}
    - {type: table, name: table_2, pos: [0.75, 2.6], size: [0.6, 0.8, 0.74]}
    - {type: trash_can, name: trash_2, pos: [0.33, 1.98], size: [0.3, 0.3, 0.45], color: [0.3, 0.3, 0.32]}
  objects:
    - {type: bottle, name: bottle, surface: table_2, at: [-0.12, 0.0], radius: 0.035, height: 0.2, color: green}
locations:
  table_1: [0.0, 0.0, 0.0]
  table_2: [0.0, 2.6, 0.0]
randomize:
  bottle: {at: [0.02, 0.02]}
goal:
  - {upright: bottle}
  - {not_moved: bottle}
  - {robot_at: table_2}
expect: {program: success, goal: pass}
limits: {sim_time: 400, transitions: 60}
cameras:
  - {name: overview, pos: [2.6, -1.4, 2.6], lookat: [0.4, 1.3, 0.5]}
