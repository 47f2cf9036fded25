roboflow_scenario: 1
name: out_no_block
description: >
  No block in the drawer: the drawer is pulled out, the take-out finds no
  block (not_found), and the program shuts the drawer before it fails.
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
locations:
  cabinet: [0.2, 0.0, 0.0]
goal:
  - {drawer: cabinet.drawer_1, state: closed}
  - {not_moved: m3}
expect: {program: failure, goal: pass}
limits: {sim_time: 150, transitions: 20}
cameras:
  - {name: overview, pos: [0.4, -0.85, 1.3], lookat: [0.85, 0.0, 0.45]}
