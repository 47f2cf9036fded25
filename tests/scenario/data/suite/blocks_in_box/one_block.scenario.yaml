roboflow_scenario: 1
name: one_block
description: One red block and the blue box on the table, for teaching block_to_box.
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.2
  arms: untucked
  head: [0.0, 0.9]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
    - {type: trash_can, name: trash, pos: [-1.0, -1.0], size: [0.35, 0.35, 0.5]}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.1, 0.1], size: [0.05, 0.05, 0.05], color: red}
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.3], size: [0.22, 0.30, 0.12], color: blue}
locations:
  table_1: [0.0, 0.0, 0.0]
  trash: [-0.4, -1.0, 3.1416]
goal:
  - {inside: [b1, bin]}
