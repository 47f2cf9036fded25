roboflow_demo: 1
name: close_drawer
scenario: close_demo.scenario.yaml
steps:
  - node: look
    look_at: {pan: 0.0, tilt: 0.75}
  - node: close
    demonstrate:
      action: push_drawer
      arm: right
      # Relative to the cabinet, which the robot sees through the marker card
      # on its top (m3): the push ends where the drawer is shut whatever its
      # opening at the start. The cabinet's frame is the middle of its
      # footprint, x out of its front (the front is at x = 0.25, a drawer open
      # by d at 0.25 + d); the closed hand, fingers horizontal, pushes at the
      # middle of the top drawer's front (z = 0.62, 4 cm above the handle).
      poses:
        # In front of the drawer even when it is fully open (0.55).
        - {relative_to: cabinet, position: [0.63, 0.0, 0.62], rpy: [0, 0, 3.14159265], gripper: closed, grasp: none}
        - {relative_to: cabinet, position: [0.50, 0.0, 0.62], rpy: [0, 0, 3.14159265], gripper: closed, allow_offset: true}
        - {relative_to: cabinet, position: [0.38, 0.0, 0.62], rpy: [0, 0, 3.14159265], gripper: closed, allow_offset: true}
        # The closed pose: the fingertips a few millimetres off the shut front.
        - {relative_to: cabinet, position: [0.27, 0.0, 0.62], rpy: [0, 0, 3.14159265], gripper: closed, allow_offset: true}
        # Back out of the way.
        - {relative_to: cabinet, position: [0.55, 0.0, 0.62], rpy: [0, 0, 3.14159265], gripper: closed, allow_offset: true}
