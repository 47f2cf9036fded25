roboflow_scenario: 1
name: three_blocks
description: >
  Three 5 cm red blocks spread over the near half of the table. b2 stands
  at [-0.08, 0.0], not [-0.05, -0.06] beside the box, where the taught
  grasp's right elbow comes within 5-9 mm of the table's edge and the
  planner's detour to another arm posture knocked the block away or let it
  slip (docs/procedures.md "The blocks_in_box scenarios").
seed: 30
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.2
  arms: untucked
  head: [0.0, 0.0]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.17, 0.11], yaw: 0.2, size: [0.05, 0.05, 0.05], color: red}
    - {type: block, name: b2, surface: table_1, at: [-0.08, 0.0], yaw: -0.4, size: [0.05, 0.05, 0.05], color: red}
    - {type: block, name: b3, surface: table_1, at: [-0.03, 0.2], yaw: 0.3, size: [0.05, 0.05, 0.05], color: red}
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.35], size: [0.22, 0.30, 0.12], color: blue}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  b1: {at: [0.02, 0.02], yaw: 0.3}
  b2: {at: [0.02, 0.02], yaw: 0.3}
  b3: {at: [0.02, 0.02], yaw: 0.3}
goal:
  - {inside: [b1, bin]}
  - {inside: [b2, bin]}
  - {inside: [b3, bin]}
expect: {program: success, goal: pass}
limits: {sim_time: 300, transitions: 100}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
