roboflow_scenario: 1
name: block_added_mid_run
description: One block on the table; a second is put down (a scenario event at 8 s) while the robot carries the first. The loop looks again after each put and takes the new one too.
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
    - {type: block, name: b1, surface: table_1, at: [-0.1, 0.05], yaw: 0.3, size: [0.05, 0.05, 0.05], color: red}
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.35], size: [0.22, 0.30, 0.12], color: blue}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  b1: {at: [0.03, 0.03], yaw: 0.8}
events:
  - {at_time: 8.0, place: {type: block, name: b2, surface: table_1, at: [-0.05, 0.2], yaw: 0.5, size: [0.05, 0.05, 0.05], color: red}}
goal:
  - {inside: [b1, bin]}
  - {inside: [b2, bin]}
expect: {program: success, goal: pass}
limits: {sim_time: 300, transitions: 100}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
