roboflow_scenario: 1
name: blocked_for_good
description: >
  A crate blocks the corridor for good: three drives fail, the program gives up where it stands, and the crate was not pushed.
seed: 40
robot:
  base: [-2.2, 0.0, 0.0]
  torso: 0.2
  arms: untucked
  head: [0.0, 0.0]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
    # A corridor closed behind the robot: the only way to the table.
    - {type: wall, name: left_wall, from: [-3.8, 0.65], to: [0.0, 0.65], height: 1.0}
    - {type: wall, name: right_wall, from: [-3.8, -0.65], to: [0.0, -0.65], height: 1.0}
    - {type: wall, name: back_wall, from: [-3.8, -0.7], to: [-3.8, 0.7], height: 1.0}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.1, 0.05], size: [0.05, 0.05, 0.05], color: red}
    # A crate in the corridor that the static map does not have: the laser sees it.
    - {type: block, name: crate, pos: [-1.2, 0.0, 0.0], size: [0.5, 0.5, 0.6], mass: 15, color: orange}
locations:
  table_1: [0.0, 0.0, 0.0]
goal:
  - {robot_at: table_1}
  - {not_moved: b1}
  - {not_moved: crate}
expect: {program: failure, goal: fail}
limits: {sim_time: 300, transitions: 20}
cameras:
  - {name: overview, pos: [0.8, -2.6, 3.2], lookat: [-1.2, 0.0, 0.3]}
