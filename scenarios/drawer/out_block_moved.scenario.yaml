roboflow_scenario: 1
name: out_block_moved
description: >
  The block elsewhere in the drawer: 2 cm further in and 8 cm to the left
  of where it was taught (at x 0.705 m, y +0.03 m with the drawer pulled
  out 0.29 m). The take-out follows the perceived block.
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
    - {type: block, name: b1, surface: cabinet.drawer_1, at: [0.05, -0.03], yaw: 3.14159265, size: [0.05, 0.05, 0.1], color: red}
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
