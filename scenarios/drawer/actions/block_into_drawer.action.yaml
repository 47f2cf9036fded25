roboflow_action: 1
name: block_into_drawer
arm: right
similarity: 0.075
landmarks:
  b1: {dims: [0.0502, 0.0533, 0.0554]}
  m7: {marker: 7}
steps:
  # pose 1 stored against landmark 'b1': the nearest perceived landmark to the tool (0.090 m x-y), the one relative_to names
  - {frame: b1, position: [-0.089613, 0.000209, 0.041069], orientation: [0.980097, -0.000109, 0.198517, 0.000579], gripper: open, joints: [-0.262009, 0.126201, -1.341495, -1.135776, 3.535833, -0.991233, -2.063454]}
  # pose 2 stored against landmark 'b1': the nearest perceived landmark to the tool (0.002 m x-y), the one relative_to names
  - {frame: b1, position: [0.002271, 0.00026, 0.001527], orientation: [0.980048, -0.000183, 0.198759, 0.000689], gripper: closed, grasp: object, joints: [-0.07095, 0.121346, -1.327196, -0.552326, 3.653288, -0.617349, -2.263035]}
  # pose 3 stored against landmark 'b1': the nearest perceived landmark to the tool (0.003 m x-y), the one relative_to names
  - {frame: b1, position: [0.002574, -0.000597, 0.05789], orientation: [0.980175, 0.000195, 0.198133, -4.0e-05], gripper: closed, joints: [-0.073607, 0.04457, -1.304777, -0.56144, 3.737656, -0.679282, -2.343539]}
  # pose 4 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [-0.00661, 0.108889, -0.170454], orientation: [0.381494, -0.603885, 0.573807, 0.400662], gripper: closed, joints: [-0.178031, 0.168397, -1.418909, -1.23788, 3.42907, -1.123999, -1.883661]}
  # pose 5 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [-0.00176, 0.029855, -0.17101], orientation: [0.09489, -0.718301, 0.682096, 0.098921], gripper: closed, joints: [0.023421, 0.082199, -1.341192, -0.572315, 4.323736, -1.39854, -2.552665]}
  # pose 6 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [-0.002147, 0.029808, -0.170928], orientation: [0.094631, -0.717975, 0.682551, 0.098395], gripper: open, joints: [0.02418, 0.082054, -1.340924, -0.570882, 4.325182, -1.398727, -2.553083]}
  # pose 7 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [-0.011362, 0.201426, -0.170262], orientation: [0.095067, -0.717544, 0.682747, 0.099752], gripper: open, joints: [0.0923, -0.176855, -1.286586, -0.387687, 4.391058, -1.597208, -2.682472]}
  # pose 8 stored against the base: relative_to: base
  - {frame: base, position: [0.399931, -0.300071, 0.999964], orientation: [0.955349, -2.3e-05, 0.295479, -9.3e-05], gripper: open, joints: [-1.007294, -0.259518, -0.871644, -2.225259, 4.416879, -1.654939, -1.931051]}
