roboflow_action: 1
name: grab
arm: right
landmarks:
  block: {dims: [0.05, 0.05, 0.05]}
steps:
  - {frame: block, position: [0, 0, 0.05], orientation: [1, 0, 0, 0], gripper: open}
  - {frame: block, position: [0, 0, 0.0], orientation: [1, 0, 0, 0], gripper: closed}
