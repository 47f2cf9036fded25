roboflow_demo: 1
name: open_drawer_full
scenario: out_demo.scenario.yaml
steps:
  - node: look
    look_at: {pan: -0.2, tilt: 0.75}
  - node: open
    demonstrate:
      action: pull_drawer_full
      arm: right
      # open_drawer's handle grasp (relative to the top drawer, seen through
      # marker 7, as it stands before the pull), then pulled out in 10 cm
      # steps, the last to 1.5 cm short of the slide's end (0.30 m; the hand
      # holds the bar 3 cm in front of the front). A target past the stop
      # leaves the hand short of it and the move reads as obstructed:
      # pulled to 1 cm short, seed 9 stopped 1.0 cm short of the release
      # pose; 2 cm short, the drawer ends 1 cm further in and the block's
      # grasp, recorded there, had the forearm in the drawer's front. The arm lags the drawer's damping by up to a centimetre,
      # hence allow_offset. Then let go and back off 10 cm.
      poses:
        - {relative_to: cabinet.drawer_1, position: [0.15, 0.0, -0.0436], rpy: [1.5708, 0, 3.14159265], gripper: open}
        - {relative_to: cabinet.drawer_1, position: [0.03, 0.0, -0.0436], rpy: [1.5708, 0, 3.14159265], gripper: open}
        - {relative_to: cabinet.drawer_1, position: [0.03, 0.0, -0.0436], rpy: [1.5708, 0, 3.14159265], gripper: closed, allow_offset: true}
        - {relative_to: cabinet.drawer_1, position: [0.13, 0.0, -0.0436], rpy: [1.5708, 0, 3.14159265], gripper: closed, allow_offset: true}
        - {relative_to: cabinet.drawer_1, position: [0.23, 0.0, -0.0436], rpy: [1.5708, 0, 3.14159265], gripper: closed, allow_offset: true}
        - {relative_to: cabinet.drawer_1, position: [0.315, 0.0, -0.0436], rpy: [1.5708, 0, 3.14159265], gripper: closed, allow_offset: true}
        - {relative_to: cabinet.drawer_1, position: [0.315, 0.0, -0.0436], rpy: [1.5708, 0, 3.14159265], gripper: open, allow_offset: true}
        - {relative_to: cabinet.drawer_1, position: [0.42, 0.0, -0.0436], rpy: [1.5708, 0, 3.14159265], gripper: open, allow_offset: true}
