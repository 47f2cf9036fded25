roboflow_action: 1
name: bottle_pick
arm: right
similarity: 0.075
landmarks:
  bottle: {dims: [0.0691, 0.0694, 0.2022]}
steps:
  - {frame: bottle, position: [-0.149585, -8.4e-05, -0.021206], orientation: [0.988769, -3.6e-05, 0.149449, 7.8e-05], gripper: open, joints: [0.71223, 1.295383, 0.304881, -2.296795, 2.702338, -1.307914, -2.974511]}
  - {frame: bottle, position: [0.000448, -0.00054, -0.021132], orientation: [0.98879, 0.000153, 0.149309, -0.000353], gripper: closed, grasp: object, joints: [0.546309, 1.049312, 0.291245, -1.873858, 2.780837, -1.103086, -3.028097]}
  - {frame: bottle, position: [0.000317, -4.2e-05, 0.058416], orientation: [0.988669, -0.000241, 0.150109, 0.00011], gripper: closed, joints: [0.530946, 0.880782, 0.268538, -1.925688, 2.773032, -1.305741, -3.114662]}
