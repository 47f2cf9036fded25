roboflow_scenario: 1
name: two_pushes
description: >
  The bottle 0.57 m ahead and 59 cm left of the robot's centre line (+-0.5 cm), on a table 1.6 m wide (a 1.2 m one ends at 60 cm): the right pick is unreachable; one push leaves it about 48 cm left, still unreachable; the second about 37 cm left and 0.62 m ahead (each push also moves it 2.5 cm forward), where the right pick holds it. Goal: the bottle held and upright.
seed: 90
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.2
  arms: untucked
  head: [0.0, 0.0]
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.6, 0.74]}
  objects:
    - {type: bottle, name: bottle, surface: table_1, at: [-0.18, 0.59], radius: 0.035, height: 0.2, color: green}
locations:
  table_1: [0.0, 0.0, 0.0]
randomize:
  bottle: {at: [0.005, 0.005]}
goal:
  - {held: bottle}
  - {upright: bottle}
expect: {program: success, goal: pass}
limits: {sim_time: 120, transitions: 20}
cameras:
  - {name: overview, pos: [2.0, -1.6, 1.9], lookat: [0.7, 0.0, 0.75]}
