roboflow_scenario: 1
name: out_of_reach
description: >
  The cup on table_1 stands at the table's far corner, out of the right arm's reach from the table's location: it is skipped (unreachable) and the robot goes on to table_2, whose cup goes into the trash can.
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
    - {type: cup, name: c1, surface: table_1, at: [0.24, 0.3], radius: 0.035, height: 0.10, color: white}
    - {type: cup, name: c2, surface: table_2, at: [-0.14, -0.1], radius: 0.035, height: 0.10, color: white}
locations:
  table_1: [0.0, 0.0, 0.0]
  table_2: [0.0, 2.6, 0.0]
randomize:
  c2: {at: [0.02, 0.02]}
goal:
  - {not_moved: c1}
  - {inside: [c2, trash_2]}
  - {robot_at: table_2}
expect: {program: success, goal: pass}
limits: {sim_time: 400, transitions: 60}
cameras:
  - {name: overview, pos: [2.6, -1.4, 2.6], lookat: [0.4, 1.3, 0.5]}
