roboflow_scenario: 1
name: big_block_raised_similarity
description: >
  big_block.scenario.yaml for blocks_in_box_similar.flow.yaml, whose put_block
  accepts landmarks up to 0.2 m off: the 15 cm block (0.17 m off) now matches
  the demonstrated block. The hand, taught to close around a 5 cm block, comes
  down onto the big block's top and is obstructed: put_block fails, the
  program fails, the block stays on the table and the goal fails.
seed: 70
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.2
  arms: untucked
  head: [0.0, 0.0]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: big, surface: table_1, at: [-0.1, 0.1], yaw: 0.3, size: [0.15, 0.15, 0.15], color: red}
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.35], size: [0.22, 0.30, 0.12], color: blue}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  big: {at: [0.02, 0.02], yaw: 0.5}
goal:
  - {inside: [big, bin]}
expect: {program: failure, goal: fail}
limits: {sim_time: 120, transitions: 20}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
