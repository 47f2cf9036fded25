roboflow_scenario: 1
name: out_demo
description: >
  The scene of the take-out-of-the-drawer demonstration: the cabinet of the
  drawer task with its top drawer shut, marker 7 on its front, marker card 3
  on its top, and a 5 x 5 x 10 cm block standing on the drawer's floor. The
  robot stands where open_drawer was taught, turned 0.2 rad to its left (the
  right shoulder forward). Pulled out 0.29 m (open_drawer_full, to 1.5 cm
  short of the slide's end), the block is in the drawer's front half, where
  the head sees it and the right arm reaches down to it.
seed: 0
robot:
  base: [0.0, 0.0, 0.2]
  torso: 0.1
  arms: untucked
  head: [0.0, 0.6]
world:
  furniture:
    - {type: cabinet, name: cabinet, pos: [1.05, 0.0], yaw: 3.14159265, size: [0.5, 0.45, 0.75], drawers: 2}
  objects:
    - {type: marker, name: m7, id: 7, size: 0.06, attach: cabinet.drawer_1}
    - {type: marker, name: m3, id: 3, size: 0.06, surface: cabinet, at: [0.1, -0.1]}
    # 7 cm nearer the front than the floor's middle, 5 cm right of it (the
    # cabinet's frame faces the robot): at x 0.685 m, y -0.05 m with the
    # drawer pulled out 0.29 m.
    - {type: block, name: b1, surface: cabinet.drawer_1, at: [0.07, 0.05], yaw: 3.14159265, size: [0.05, 0.05, 0.1], color: red}
locations:
  cabinet: [0.2, 0.0, 0.0]
goal:
  - {resting_on: [b1, cabinet]}
  - {upright: b1}
  - {drawer: cabinet.drawer_1, state: closed}
expect: {program: success, goal: pass}
limits: {sim_time: 150, transitions: 20}
cameras:
  - {name: overview, pos: [0.4, -0.85, 1.3], lookat: [0.85, 0.0, 0.45]}
