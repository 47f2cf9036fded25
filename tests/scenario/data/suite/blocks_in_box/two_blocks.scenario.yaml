roboflow_scenario: 1
name: two_blocks
seed: 10
robot: {torso: 0.2, arms: untucked, head: [0.0, 0.9]}
world:
  furniture:
    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}
  objects:
    - {type: block, name: b1, surface: table_1, at: [-0.1, 0.1], size: [0.05, 0.05, 0.05], color: red}
    - {type: block, name: b2, surface: table_1, at: [0.1, 0.15], size: [0.05, 0.05, 0.05], color: green}
    - {type: box, name: bin, surface: table_1, at: [0.0, -0.3], size: [0.22, 0.30, 0.12], color: blue}
randomize:
  b1: {at: [0.05, 0.05], yaw: 0.5}
  b2: {at: [0.05, 0.05]}
goal:
  - {inside: [b1, bin]}
  - {inside: [b2, bin]}
expect: {program: success, goal: pass}
