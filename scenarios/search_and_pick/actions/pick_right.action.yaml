roboflow_action: 1
name: pick_right
arm: right
similarity: 0.075
landmarks:
  b1: {dims: [0.0497, 0.0512, 0.0517]}
steps:
  - {frame: b1, position: [-0.080241, 0.000408, 0.179131], orientation: [0.877645, -0.000274, 0.479311, 0.000357], gripper: open, joints: [0.690778, 0.412263, 0.592197, -1.787683, 2.366642, -2.044756, 2.750212]}
  - {frame: b1, position: [-0.000267, -0.000466, 0.012851], orientation: [0.877089, -5.4e-05, 0.480327, -0.00028], gripper: closed, grasp: object, joints: [0.666958, 0.651825, 0.726725, -1.528792, 2.589307, -1.622426, 2.91888]}
  - {frame: b1, position: [-0.000127, -0.000126, 0.150032], orientation: [0.878096, 0.000222, 0.478484, -3.1e-05], gripper: closed, joints: [0.622932, 0.40512, 0.623094, -1.528808, 2.460546, -1.844778, 2.863782]}
