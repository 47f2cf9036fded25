roboflow_scenario: 1
name: nowhere
description: >
  The block is on a third table behind the robot's start, where no look at
  either place points: every one of the six looks ends in not_found, and the
  program ends as failure at place_2. The goal says the robot searched
  (it stands at place_2) and picked nothing (the block and the bottle are
  where they were).
seed: 140
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.2
  # The untucked arms swung out (shoulder pan ±1.2): untucked, the grippers
  # hide 0.45 < |y| < 0.65 m of the table from the head camera (README.md).
  arms: {left: [1.2, 1.0, 0.0, -2.05, 0.0, -0.1, 0.0], right: [-1.2, 1.0, 0.0, -2.05, 0.0, -0.1, 0.0]}
  head: [0.0, 0.0]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.6, 0.74]}
    - {type: table, name: table_2, pos: [-1.0, 1.55], size: [1.6, 0.6, 0.74]}
    - {type: table, name: table_3, pos: [-1.0, -1.5], size: [0.6, 0.6, 0.74]}
  objects:
    - {type: block, name: b1, surface: table_3, at: [0.0, 0.0], size: [0.05, 0.05, 0.05], color: red}
    - {type: bottle, name: bottle, surface: table_1, at: [0.05, 0.1], radius: 0.035, height: 0.2, color: green}
locations:
  place_1: [0.0, 0.0, 0.0]
  place_2: [-1.0, 0.8, 1.5708]
randomize:
  b1: {at: [0.02, 0.02], yaw: 0.5}
goal:
  - {robot_at: place_2}
  - {not_moved: b1}
  - {upright: bottle}
  - {not_moved: bottle}
expect: {program: failure, goal: pass}
limits: {sim_time: 300, transitions: 40}
cameras:
  - {name: overview, pos: [2.4, -1.3, 2.6], lookat: [0.0, 0.4, 0.5]}
