roboflow_scenario: 1
name: tall_block
description: >
  A red block 5 x 5 x 14 cm, too tall for the taught grasp: it matches (0.09 m off, within the program's 0.12 m), the taught grasp closes 1.35 cm above its centre and lifts it, but the carry over the box, taught for a block 5 cm tall, puts its bottom 1.5 cm below the rim (it hangs 8.4 cm under the grip): it catches on the box, slips out of the fingers (failed_check slip) and stays propped on the rim: the program fails, the block is not in the box.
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
    - {type: block, name: tall, surface: table_1, at: [-0.1, 0.1], yaw: 0.2, size: [0.05, 0.05, 0.14], color: red}
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.35], size: [0.22, 0.30, 0.12], color: blue}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  tall: {at: [0.02, 0.02], yaw: 0.3}
goal:
  - {inside: [tall, bin]}
expect: {program: failure, goal: fail}
limits: {sim_time: 300, transitions: 60}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
