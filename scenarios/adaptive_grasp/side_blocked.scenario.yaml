roboflow_scenario: 1
name: side_blocked
description: >
  A fixed blue board (a bolted-down block, 16 cm long, 2.5 cm thick, 8 cm tall: too unlike the cup to be taken for it, and low enough for the forearm of a top grasp to pass over) stands 3.5 cm to the left of the cup (which varies in x only), where the side grasp's left finger would go: the side pick finds no collision-free path (unreachable) and the top pick, whose fingers close front to back, takes the cup.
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
    - {type: cup, name: c1, surface: table_1, at: [-0.14, -0.1], radius: 0.035, height: 0.10, color: white}
    - {type: block, name: post, surface: table_1, at: [-0.14, -0.0175], size: [0.16, 0.025, 0.08], color: blue, fixed: true}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  c1: {at: [0.02, 0.0]}
goal:
  - {held: c1}
expect: {program: success, goal: pass}
limits: {sim_time: 120, transitions: 20}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
