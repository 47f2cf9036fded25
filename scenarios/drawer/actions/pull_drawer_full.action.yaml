roboflow_action: 1
name: pull_drawer_full
arm: right
similarity: 0.075
landmarks:
  m7: {marker: 7}
steps:
  # pose 1 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [-0.002674, -0.094149, 0.149117], orientation: [0.706556, 0.0056, 0.707609, -0.006142], gripper: open, joints: [0.537566, 1.240627, 0.597335, -1.50542, 2.400291, -0.242561, -1.030319]}
  # pose 2 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [-0.002508, -0.093075, 0.028988], orientation: [0.706778, 0.006482, 0.707383, -0.005675], gripper: open, joints: [0.394522, 0.930213, 0.674882, -1.074259, 2.300165, -0.029756, -1.112068]}
  # pose 3 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [-0.002788, -0.094097, 0.029064], orientation: [0.706595, 0.005761, 0.707568, -0.006146], gripper: closed, grasp: object, joints: [0.39486, 0.93032, 0.675784, -1.0724, 2.299717, -0.029289, -1.112316]}
  # pose 4 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [-0.002664, -0.09443, 0.128905], orientation: [0.706744, 0.005256, 0.707418, -0.006729], gripper: closed, joints: [0.480224, 1.203729, 0.543072, -1.447319, 2.348673, -0.232566, -0.980278]}
  # pose 5 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [-0.002913, -0.094384, 0.221007], orientation: [0.711053, 0.00031, 0.703032, -0.012253], gripper: closed, joints: [0.711337, 1.388172, 0.691933, -1.694887, 2.367013, -0.347846, -0.9418]}
  # pose 6 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [-0.00848, -0.094231, 0.32197], orientation: [0.699256, 0.005683, 0.714821, -0.00624], gripper: closed, joints: [-0.650711, 1.350292, -1.501097, -1.805846, 1.925563, -1.099633, -0.275327]}
  # pose 7 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [-0.003904, -0.094297, 0.319713], orientation: [0.704659, 0.005418, 0.709495, -0.006498], gripper: open, joints: [-0.654065, 1.349664, -1.496178, -1.804963, 1.924793, -1.106539, -0.274925]}
  # pose 8 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [0.027982, -0.089524, 0.386215], orientation: [0.737824, 0.009293, 0.674827, 0.011767], gripper: open, joints: [-0.874425, 1.364776, -1.850837, -1.880205, 1.804857, -1.322361, -0.265343]}
