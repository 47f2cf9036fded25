roboflow_action: 1
name: pull_drawer
arm: right
similarity: 0.075
landmarks:
  m7: {marker: 7}
steps:
  # pose 1 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [8.4e-05, -0.091978, 0.148932], orientation: [0.706219, 0.000481, 0.707992, 0.001068], gripper: open, joints: [0.529232, 1.200217, 0.321623, -1.40834, 2.188615, -0.278895, -0.754433]}
  # pose 2 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [0.000307, -0.090457, 0.028751], orientation: [0.706524, 0.001647, 0.707685, 0.001434], gripper: open, joints: [0.402549, 0.891945, 0.311663, -0.91508, 1.359302, -0.157662, 0.01859]}
  # pose 3 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [-2.6e-05, -0.091561, 0.028872], orientation: [0.706314, 0.000615, 0.707897, 0.001067], gripper: closed, grasp: object, joints: [0.402755, 0.892169, 0.311645, -0.913168, 1.358824, -0.157652, 0.018515]}
  # pose 4 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [0.000661, -0.092203, 0.11848], orientation: [0.707002, -1.2e-05, 0.707211, 0.000451], gripper: closed, joints: [0.49582, 1.128115, 0.317459, -1.302478, 2.116839, -0.243452, -0.696133]}
  # pose 5 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [0.000524, -0.092223, 0.148671], orientation: [0.706779, 6.1e-05, 0.707435, 0.000465], gripper: closed, joints: [0.508862, 1.203522, 0.285737, -1.409226, 2.169212, -0.293618, -0.722881]}
  # pose 6 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [0.000484, -0.092211, 0.148886], orientation: [0.706595, 0.000216, 0.707618, 0.000666], gripper: open, joints: [0.509057, 1.204112, 0.285867, -1.409752, 2.168972, -0.29289, -0.722594]}
  # pose 7 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [0.000383, -0.092192, 0.268962], orientation: [0.706231, 0.000549, 0.707981, 0.001004], gripper: open, joints: [-0.285175, 1.267172, -1.162028, -1.673561, 2.018146, -0.94029, -0.271008]}
