roboflow_action: 1
name: bottle_push
arm: left
similarity: 0.075
landmarks:
  bottle: {dims: [0.0688, 0.0693, 0.2008]}
steps:
  # pose 1 stored against landmark 'bottle': the nearest perceived landmark to the tool (0.225 m x-y), the one relative_to names
  - {frame: bottle, position: [-0.049289, 0.219642, 0.148757], orientation: [0.957956, -0.037069, 0.245257, 0.144209], gripper: closed, joints: [1.220113, -0.246893, 1.573436, -1.723251, 2.269187, -0.887157, 1.969101]}
  # pose 2 stored against landmark 'bottle': the nearest perceived landmark to the tool (0.099 m x-y), the one relative_to names
  - {frame: bottle, position: [0.000741, 0.099178, 0.099253], orientation: [0.95812, -0.036805, 0.244893, 0.143799], gripper: closed, joints: [0.982661, -0.169192, 1.637162, -1.784679, 2.477198, -1.099439, 1.722589]}
  # pose 3 stored against landmark 'bottle': the nearest perceived landmark to the tool (0.100 m x-y), the one relative_to names
  - {frame: bottle, position: [0.000225, 0.099769, -0.076619], orientation: [0.957834, -0.036915, 0.245632, 0.144415], gripper: closed, joints: [0.964784, 0.147245, 1.856006, -1.716973, 2.898315, -1.037346, 1.558768]}
  # pose 4 stored against landmark 'bottle': the nearest perceived landmark to the tool (0.030 m x-y), the one relative_to names
  - {frame: bottle, position: [0.000709, -0.029992, -0.07497], orientation: [0.958164, -0.036835, 0.244156, 0.144754], gripper: closed, joints: [0.75436, 0.19596, 1.822934, -1.813442, 2.924459, -1.338234, 1.476603]}
  # pose 5 stored against landmark 'bottle': the nearest perceived landmark to the tool (0.111 m x-y), the one relative_to names
  - {frame: bottle, position: [-0.09945, 0.050277, 0.149862], orientation: [0.958135, -0.037047, 0.244222, 0.144778], gripper: closed, joints: [1.029758, -0.207362, 1.431216, -2.112428, 2.385529, -1.424708, 1.662956]}
  # pose 6 stored against the base: relative_to: base
  - {frame: base, position: [0.399836, 0.550166, 1.200264], orientation: [0.958078, -0.037024, 0.244325, 0.144989], gripper: closed, joints: [1.496682, -0.469625, 1.052587, -1.743273, 1.726674, -1.150556, 2.331891]}
