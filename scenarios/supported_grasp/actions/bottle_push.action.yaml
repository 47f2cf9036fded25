roboflow_action: 1
name: bottle_push
arm: left
similarity: 0.075
# Switched on by hand after recording (docs/actions.md `verify`): after the
# push the bottle must stand where the demonstration's ended, 10.9 cm to the
# right of where it stood, upright (a toppled bottle is not alike).
verify: true
effect: {object: bottle, relative_to: bottle, position: [0.0234, -0.109, 0.0003]}
landmarks:
  bottle: {dims: [0.0689, 0.0694, 0.2008]}
steps:
  # pose 1 stored against landmark 'bottle': the nearest perceived landmark to the tool (0.225 m x-y), the one relative_to names
  - {frame: bottle, position: [-0.049528, 0.21979, 0.148786], orientation: [0.957956, -0.037069, 0.245257, 0.144209], gripper: closed, joints: [1.220113, -0.246893, 1.573436, -1.723251, 2.269187, -0.887157, 1.969101]}
  # pose 2 stored against landmark 'bottle': the nearest perceived landmark to the tool (0.099 m x-y), the one relative_to names
  - {frame: bottle, position: [0.000502, 0.099327, 0.099282], orientation: [0.95812, -0.036805, 0.244893, 0.143799], gripper: closed, joints: [0.982661, -0.169192, 1.637162, -1.784679, 2.477198, -1.099439, 1.722589]}
  # pose 3 stored against landmark 'bottle': the nearest perceived landmark to the tool (0.100 m x-y), the one relative_to names
  - {frame: bottle, position: [-1.4e-05, 0.099918, -0.07659], orientation: [0.957834, -0.036915, 0.245632, 0.144415], gripper: closed, joints: [0.964784, 0.147245, 1.856006, -1.716973, 2.898315, -1.037346, 1.558768]}
  # pose 4 stored against landmark 'bottle': the nearest perceived landmark to the tool (0.030 m x-y), the one relative_to names
  - {frame: bottle, position: [0.000549, -0.029672, -0.07478], orientation: [0.958173, -0.036988, 0.243733, 0.145366], gripper: closed, joints: [0.75429, 0.196155, 1.822563, -1.813262, 2.925177, -1.339391, 1.476124]}
  # pose 5 stored against landmark 'bottle': the nearest perceived landmark to the tool (0.112 m x-y), the one relative_to names
  - {frame: bottle, position: [-0.099683, 0.050422, 0.149886], orientation: [0.958134, -0.037055, 0.244226, 0.144776], gripper: closed, joints: [1.029751, -0.207381, 1.431251, -2.112414, 2.385523, -1.424672, 1.662919]}
  # pose 6 stored against the base: relative_to: base
  - {frame: base, position: [0.399836, 0.550165, 1.200263], orientation: [0.958078, -0.037024, 0.244325, 0.144988], gripper: closed, joints: [1.496703, -0.469669, 1.052634, -1.743269, 1.726641, -1.150493, 2.33188]}
