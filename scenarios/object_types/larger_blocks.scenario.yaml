roboflow_scenario: 1
name: larger_blocks
description: >
  Two larger red blocks: a 6 cm cube (0.02 m from the taught block) and a long 13 x 5 x 5 cm block (0.09 m: beyond the action's 0.075 m, within the program's 0.12 m, so only the edited threshold takes it). Both end in the bin. The long block stands at [-0.03, -0.02], not [-0.05, -0.08] beside the box, where the taught grasp's elbow comes within 7 mm of the table's edge and the planner's detour knocked it away (docs/paper_tasks.md).
seed: 40
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.2
  arms: untucked
  head: [0.0, 0.0]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: b6, surface: table_1, at: [-0.1, 0.1], yaw: 0.2, size: [0.06, 0.06, 0.06], color: red}
    - {type: block, name: long, surface: table_1, at: [-0.03, -0.02], yaw: -0.3, size: [0.13, 0.05, 0.05], color: red}
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.35], size: [0.22, 0.30, 0.12], color: blue}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  b6: {at: [0.02, 0.02], yaw: 0.3}
  long: {at: [0.02, 0.02], yaw: 0.3}
goal:
  - {inside: [b6, bin]}
  - {inside: [long, bin]}
expect: {program: success, goal: pass}
limits: {sim_time: 300, transitions: 60}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
