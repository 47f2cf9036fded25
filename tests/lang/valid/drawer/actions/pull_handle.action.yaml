roboflow_action: 1
name: pull_handle
arm: right
landmarks:
  handle: {marker: 7}
steps:
  - {frame: handle, position: [0, 0, 0.10], orientation: [0.7071, 0, 0.7071, 0], gripper: open}
  - {frame: handle, position: [0, 0, 0.01], orientation: [0.7071, 0, 0.7071, 0], gripper: closed}
  - {frame: handle, position: [0, 0, 0.25], orientation: [0.7071, 0, 0.7071, 0], gripper: closed}
  - {frame: handle, position: [0, 0, 0.25], orientation: [0.7071, 0, 0.7071, 0], gripper: open}
