roboflow_scenario: 1
name: close_opened_by_event
description: >
  The drawer is shut when the run starts; once the robot has begun (after
  its first node), someone pulls the top drawer 20 cm open (a set_drawer
  event). The push, taught against the cabinet's marker card, still ends
  with the drawer shut.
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
    # A marker card on the cabinet top: the cabinet's own frame, which a
    # drawer's marker is not (it moves with the drawer).
    - {type: marker, name: m3, id: 3, size: 0.06, surface: cabinet, at: [0.1, -0.1]}
    - {type: block, name: b1, surface: cabinet, at: [0.0, 0.1], size: [0.05, 0.05, 0.05], color: red}
events:
  - {after_node: {node: look}, set_drawer: {drawer: cabinet.drawer_1, opening: 0.2}}
locations:
  cabinet: [0.2, 0.0, 0.0]
goal:
  - {drawer: cabinet.drawer_1, state: closed}
  - {not_moved: b1}
expect: {program: success, goal: pass}
limits: {sim_time: 60, transitions: 10}
cameras:
  - {name: overview, pos: [0.4, -0.85, 1.3], lookat: [0.85, 0.0, 0.45]}
