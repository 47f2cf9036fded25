roboflow_scenario: 1
name: stack_cups_demo
description: >
  The demonstration scene for stacking cups: one white paper cup (7 cm rim,
  10 cm tall) standing free and two more already nested into one stack (c3
  starts just above c2's rim and drops into it while the robot looks down).
  The teacher puts c1 into the stack (demo.demo.yaml), so the recorded
  action's target landmark has a stack's dims and its moved landmark a single
  cup's: in a run the free cup is the one picked and the stack the one it goes
  into, whichever stack is already there.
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
    - {type: cup, name: c1, surface: table_1, at: [-0.12, 0.12], radius: 0.035, height: 0.10, color: white}
    - {type: cup, name: c2, surface: table_1, at: [-0.12, -0.08], radius: 0.035, height: 0.10, color: white}
    - {type: cup, name: c3, pos: [0.63, -0.08, 0.843], radius: 0.035, height: 0.10, color: white}
locations:
  table_1: [0.0, 0.0, 0.0]
goal:
  - {stack: [c1, c2, c3]}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
