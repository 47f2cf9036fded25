roboflow_scenario: 1
name: in_demo
description: >
  The scene of the put-into-the-drawer demonstration: the cabinet of the
  drawer task with its top drawer shut, marker 7 on its front, marker card 3
  on its top and a 5 cm block near the top's front edge, where the right arm
  reaches it with a side grasp. The robot stands 5 cm further back than in
  open_drawer's scenes and turned 0.2 rad to its left (the right shoulder
  forward), so that a second pull still reaches the handle.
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
    - {type: block, name: b1, surface: cabinet, at: [0.2, 0.08], yaw: 3.14159265, size: [0.05, 0.05, 0.05], color: red}
locations:
  cabinet: [0.2, 0.0, 0.0]
goal:
  - {inside: [b1, cabinet.drawer_1]}
  - {drawer: cabinet.drawer_1, state: closed}
expect: {program: success, goal: pass}
limits: {sim_time: 120, transitions: 20}
cameras:
  - {name: overview, pos: [0.4, -0.85, 1.3], lookat: [0.85, 0.0, 0.45]}
