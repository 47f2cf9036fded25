roboflow_scenario: 1
name: eraser
description: >
  A white eraser, 6 x 2.5 x 2 cm (a block), where the demonstrated block stood (+-2 cm): 0.04 m from the taught block's dims, it matches; the taught grasp holds it and it ends in the bin.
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
    - {type: block, name: eraser, surface: table_1, at: [-0.1, 0.1], yaw: 0.2, size: [0.06, 0.025, 0.02], color: white}
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.35], size: [0.22, 0.30, 0.12], color: blue}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  eraser: {at: [0.02, 0.02], yaw: 0.3}
goal:
  - {inside: [eraser, bin]}
expect: {program: success, goal: pass}
limits: {sim_time: 300, transitions: 60}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
