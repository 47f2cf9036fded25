roboflow_scenario: 1
name: out_marker_hidden
description: >
  A card hangs in front of the top drawer's marker: the pull's landmark is
  not found and nothing is opened. The block stays on the shut drawer's
  floor, under the cabinet's top (inside its footprint, 0.22 m lower): the
  near miss of the goal's resting_on, which must fail.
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
    - {type: block, name: b1, surface: cabinet.drawer_1, at: [0.07, 0.05], yaw: 3.14159265, size: [0.05, 0.05, 0.1], color: red}
    # Just in front of marker 7 (its centre at 0.67 m), above the handle (0.58 m).
    - {type: block, name: card, pos: [0.79, 0.0, 0.64], size: [0.008, 0.14, 0.15], fixed: true, color: white}
locations:
  cabinet: [0.2, 0.0, 0.0]
goal:
  - {resting_on: [b1, cabinet]}
  - {upright: b1}
  - {drawer: cabinet.drawer_1, state: closed}
expect: {program: failure, goal: fail}
limits: {sim_time: 150, transitions: 20}
cameras:
  - {name: overview, pos: [0.4, -0.85, 1.3], lookat: [0.85, 0.0, 0.45]}
