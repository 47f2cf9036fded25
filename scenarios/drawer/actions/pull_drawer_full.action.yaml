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
  - {frame: m7, position: [-0.00838, -0.094235, 0.316896], orientation: [0.699452, 0.005695, 0.714629, -0.006225], gripper: closed, joints: [-0.638675, 1.348989, -1.476481, -1.799874, 1.930014, -1.087515, -0.276654]}
  # pose 7 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [-0.003923, -0.094299, 0.314713], orientation: [0.704655, 0.005428, 0.7095, -0.006488], gripper: open, joints: [-0.641946, 1.348426, -1.471671, -1.799017, 1.92928, -1.094052, -0.276307]}
  # pose 8 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [0.027911, -0.08959, 0.386243], orientation: [0.737776, 0.009249, 0.674876, 0.011925], gripper: open, joints: [-0.874363, 1.364741, -1.851023, -1.879922, 1.8046, -1.322354, -0.265245]}
