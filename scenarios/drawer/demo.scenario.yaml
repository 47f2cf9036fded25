roboflow_scenario: 1
name: demo
description: >
  The demonstration scene: a two-drawer cabinet facing the PR2, ArUco
  marker 7 on the top drawer's front, a block on the cabinet top. The
  teacher opens the top drawer by its handle (open_drawer.demo.yaml).
seed: 0
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.1
  arms: untucked
  head: [0.0, 0.6]
world:
  furniture:
    - {type: cabinet, name: cabinet, pos: [1.05, 0.0], yaw: 3.14159265, size: [0.5, 0.45, 0.75], drawers: 2}
  objects:
    - {type: marker, name: m7, id: 7, size: 0.06, attach: cabinet.drawer_1}
    - {type: block, name: b1, surface: cabinet, at: [0.0, 0.1], size: [0.05, 0.05, 0.05], color: red}
locations:
  cabinet: [0.2, 0.0, 0.0]
goal:
  - {drawer: cabinet.drawer_1, state: open}
  - {not_moved: b1}
expect: {program: success, goal: pass}
limits: {sim_time: 60, transitions: 10}
cameras:
  - {name: overview, pos: [0.4, -0.85, 1.3], lookat: [0.85, 0.0, 0.45]}
