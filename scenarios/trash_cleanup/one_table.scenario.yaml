roboflow_scenario: 1
name: one_table
description: >
  Cups on table_2 only: nothing to do at table_1 (not_found at once), then both cups of table_2 go into its trash can.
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
    - {type: cup, name: c1, surface: table_2, at: [-0.14, -0.1], radius: 0.035, height: 0.10, color: white}
    - {type: cup, name: c2, surface: table_2, at: [-0.12, -0.24], radius: 0.035, height: 0.10, color: white}
locations:
  table_1: [0.0, 0.0, 0.0]
  table_2: [0.0, 2.6, 0.0]
randomize:
  c1: {at: [0.02, 0.02]}
  c2: {at: [0.02, 0.02]}
goal:
  - {inside: [c1, trash_2]}
  - {inside: [c2, trash_2]}
  - {robot_at: table_2}
expect: {program: success, goal: pass}
limits: {sim_time: 400, transitions: 60}
cameras:
  - {name: overview, pos: [2.6, -1.4, 2.6], lookat: [0.4, 1.3, 0.5]}
