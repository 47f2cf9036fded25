roboflow_scenario: 1
name: four_cups
description: >
  Four cups: three puts end as one stack of four. The row is 11 cm apart,
  centred on the robot (y +-0.165 m, each cup +-1.5 cm), so that it spans no
  more than three_cups' (+-0.18 m): at 12 cm (y +0.17 to -0.19) a cup drawn at
  the right end, y -0.20, left the top grasp's IK no solution whose right
  elbow clears the table (stack_cups README).
seed: 0
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.2
  arms: untucked
  head: [0.0, 0.0]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: cup, name: c1, surface: table_1, at: [-0.12, 0.165], radius: 0.035, height: 0.10, color: white}
    - {type: cup, name: c2, surface: table_1, at: [-0.12, 0.055], radius: 0.035, height: 0.10, color: white}
    - {type: cup, name: c3, surface: table_1, at: [-0.12, -0.055], radius: 0.035, height: 0.10, color: white}
    - {type: cup, name: c4, surface: table_1, at: [-0.12, -0.165], radius: 0.035, height: 0.10, color: white}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  c1: {at: [0.015, 0.015]}
  c2: {at: [0.015, 0.015]}
  c3: {at: [0.015, 0.015]}
  c4: {at: [0.015, 0.015]}
goal:
  - {stack: [c1, c2, c3, c4]}
expect: {program: success, goal: pass}
limits: {sim_time: 300, transitions: 100}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
