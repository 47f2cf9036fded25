roboflow_scenario: 1
name: in_block_moved
description: >
  The block 12 cm to the left of where it was taught (y +0.04 m instead
  of -0.08 m) and 1 cm nearer: the pick follows the perceived block, the
  put the perceived drawer.
seed: 0
robot:
  base: [-0.05, 0.0, 0.2]
  torso: 0.1
  arms: untucked
  head: [0.0, 0.6]
world:
  furniture:
    - {type: cabinet, name: cabinet, pos: [1.05, 0.0], yaw: 3.14159265, size: [0.5, 0.45, 0.75], drawers: 2}
  objects:
    - {type: marker, name: m7, id: 7, size: 0.06, attach: cabinet.drawer_1}
    - {type: marker, name: m3, id: 3, size: 0.06, surface: cabinet, at: [0.1, -0.1]}
    - {type: block, name: b1, surface: cabinet, at: [0.19, -0.04], yaw: 3.14159265, size: [0.05, 0.05, 0.05], color: red}
locations:
  cabinet: [0.2, 0.0, 0.0]
goal:
  - {inside: [b1, cabinet.drawer_1]}
  - {drawer: cabinet.drawer_1, state: closed}
expect: {program: success, goal: pass}
limits: {sim_time: 120, transitions: 20}
cameras:
  - {name: overview, pos: [0.4, -0.85, 1.3], lookat: [0.85, 0.0, 0.45]}
