roboflow_action: 1
name: push_drawer
arm: right
similarity: 0.075
# Switched on by hand after recording (docs/actions.md `verify`): the push
# must leave the drawer's marker 7 where the demonstration left it, shut.
verify: true
effect: {object: {marker: 7}, relative_to: m3, position: [0.1502, 0.1016, -0.0866]}
landmarks:
  m3: {marker: 3}
steps:
  # pose 1 stored against landmark 'm3': relative_to names 'cabinet', perceived through its marker 3
  - {frame: m3, position: [0.528222, 0.101471, -0.140333], orientation: [0.003404, -0.004375, -0.004096, -0.999976], gripper: closed, grasp: none, joints: [-0.461805, 1.355357, -1.517238, -1.951723, 1.972958, -1.174778, -1.988183]}
  # pose 2 stored against landmark 'm3': relative_to names 'cabinet', perceived through its marker 3
  - {frame: m3, position: [0.397369, 0.101919, -0.138166], orientation: [0.002126, -0.005328, -0.004339, -0.999974], gripper: closed, joints: [-0.286434, 1.11983, -1.224461, -1.71976, 2.17467, -1.059326, -1.896224]}
  # pose 3 stored against landmark 'm3': relative_to names 'cabinet', perceived through its marker 3
  - {frame: m3, position: [0.278983, 0.099884, -0.140414], orientation: [0.00317, -0.002109, -0.004644, -0.999982], gripper: closed, joints: [-0.177013, 0.905835, -1.094194, -1.384228, 2.26762, -0.908256, -1.742127]}
  # pose 4 stored against landmark 'm3': relative_to names 'cabinet', perceived through its marker 3
  - {frame: m3, position: [0.168771, 0.099223, -0.136604], orientation: [0.002765, -0.004752, -0.005391, -0.99997], gripper: closed, joints: [-0.048918, 0.700369, -1.001944, -0.949998, 2.224444, -0.708393, -1.506576]}
  # pose 5 stored against landmark 'm3': relative_to names 'cabinet', perceived through its marker 3
  - {frame: m3, position: [0.448192, 0.100937, -0.139508], orientation: [0.003414, -0.004608, -0.004102, -0.999975], gripper: closed, joints: [-0.327669, 1.234235, -1.278278, -1.828542, 2.100752, -1.083703, -1.956784]}
