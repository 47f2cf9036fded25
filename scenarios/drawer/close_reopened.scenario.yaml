roboflow_scenario: 1
name: close_reopened
description: >
  The near miss of the push's effect check (verify): the drawer starts 20 cm
  open as taught and the push shuts it, but while the hand backs off
  someone pulls it 10 cm open again (a set_drawer event at 6 s, during the
  last step). Every move is reached; the fresh frame after the steps shows
  marker 7 10 cm from where the demonstration left it, so the push is a
  failure, and the goal (drawer closed) fails too.
seed: 0
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.1
  arms: untucked
  head: [0.0, 0.6]
world:
  furniture:
    - {type: cabinet, name: cabinet, pos: [1.05, 0.0], yaw: 3.14159265, size: [0.5, 0.45, 0.75], drawers: {drawer_1: 0.2, drawer_2: 0}}
  objects:
    - {type: marker, name: m7, id: 7, size: 0.06, attach: cabinet.drawer_1}
    # A marker card on the cabinet top: the cabinet's own frame, which a
    # drawer's marker is not (it moves with the drawer).
    - {type: marker, name: m3, id: 3, size: 0.06, surface: cabinet, at: [0.1, -0.1]}
    - {type: block, name: b1, surface: cabinet, at: [0.0, 0.1], size: [0.05, 0.05, 0.05], color: red}
events:
  - {at_time: 6.0, set_drawer: {drawer: cabinet.drawer_1, opening: 0.1}}
locations:
  cabinet: [0.2, 0.0, 0.0]
goal:
  - {drawer: cabinet.drawer_1, state: closed}
  - {not_moved: b1}
expect: {program: failure, goal: fail}
limits: {sim_time: 60, transitions: 10}
cameras:
  - {name: overview, pos: [0.4, -0.85, 1.3], lookat: [0.85, 0.0, 0.45]}
