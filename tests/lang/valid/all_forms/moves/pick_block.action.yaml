roboflow_action: 1
name: pick_block
arm: right
landmarks:
  block: {dims: [0.05, 0.05, 0.05]}
steps:
  - {frame: block, position: [0, 0, 0.1], orientation: [0.7071, 0, 0.7071, 0], gripper: open}
  - {frame: block, position: [0, 0, 0.0], orientation: [0.7071, 0, 0.7071, 0], gripper: closed}
