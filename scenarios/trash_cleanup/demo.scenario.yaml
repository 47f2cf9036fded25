roboflow_scenario: 1
name: trash_cleanup_demo
description: >
  The demonstration scene for the trash clean-up: one white paper cup (7 cm
  rim, 10 cm tall) on table_1 and the trash can beside the table, on the
  robot's right, where the robot stands at the table. The teacher shows how to
  pick the cup from the side and drop it into the trash can (demo.demo.yaml).
seed: 0
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.2
  arms: untucked
  head: [0.0, 0.0]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 0.8, 0.74]}
    # Beside the table on the robot's right, in the right arm's reach from the
    # table's location: every table of the task has one in the same place.
    - {type: trash_can, name: trash_1, pos: [0.33, -0.62], size: [0.3, 0.3, 0.45], color: [0.3, 0.3, 0.32]}
  objects:
    - {type: cup, name: c1, surface: table_1, at: [-0.14, -0.1], radius: 0.035, height: 0.10, color: white}
locations:
  table_1: [0.0, 0.0, 0.0]
goal:
  - {inside: [c1, trash_1]}
limits: {sim_time: 120, transitions: 20}
cameras:
  - {name: overview, pos: [1.8, -2.2, 1.9], lookat: [0.5, -0.3, 0.6]}
