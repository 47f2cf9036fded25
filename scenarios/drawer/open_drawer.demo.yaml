roboflow_demo: 1
name: open_drawer
scenario: demo.scenario.yaml
steps:
  - node: look
    look_at: {pan: 0.0, tilt: 0.75}
  - node: open
    demonstrate:
      action: pull_drawer
      arm: right
      # Every pose is relative to the top drawer, which the robot sees through
      # marker 7 on its front: the recorder stores them against the marker.
      # The drawer's frame is the middle of its front, x out of the front: the
      # handle bar is 3.5 cm proud of it and 4.4 cm below the middle. The hand
      # comes at it horizontally (yaw pi), rolled 90 degrees so that the
      # fingers close vertically on the bar.
      poses:
        - {relative_to: cabinet.drawer_1, position: [0.15, 0.0, -0.0436], rpy: [1.5708, 0, 3.14159265], gripper: open}
        - {relative_to: cabinet.drawer_1, position: [0.03, 0.0, -0.0436], rpy: [1.5708, 0, 3.14159265], gripper: open}
        # The close on the bar and the pull: the arm lags behind the
        # drawer's damping by up to a centimetre, hence allow_offset.
        - {relative_to: cabinet.drawer_1, position: [0.03, 0.0, -0.0436], rpy: [1.5708, 0, 3.14159265], gripper: closed, allow_offset: true}
        - {relative_to: cabinet.drawer_1, position: [0.12, 0.0, -0.0436], rpy: [1.5708, 0, 3.14159265], gripper: closed, allow_offset: true}
        - {relative_to: cabinet.drawer_1, position: [0.15, 0.0, -0.0436], rpy: [1.5708, 0, 3.14159265], gripper: closed, allow_offset: true}
        # Let go and back off straight out.
        - {relative_to: cabinet.drawer_1, position: [0.15, 0.0, -0.0436], rpy: [1.5708, 0, 3.14159265], gripper: open, allow_offset: true}
        - {relative_to: cabinet.drawer_1, position: [0.27, 0.0, -0.0436], rpy: [1.5708, 0, 3.14159265], gripper: open, allow_offset: true}
