roboflow_scenario: 1
name: clear_path
description: >
  Nothing in the corridor: the first drive arrives.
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
locations:
  table_1: [0.0, 0.0, 0.0]
goal:
  - {robot_at: table_1}
  - {not_moved: b1}
expect: {program: success, goal: pass}
limits: {sim_time: 300, transitions: 20}
cameras:
  - {name: overview, pos: [0.8, -2.6, 3.2], lookat: [-1.2, 0.0, 0.3]}
