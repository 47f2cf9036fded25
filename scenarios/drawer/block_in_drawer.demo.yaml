roboflow_demo: 1
name: block_in_drawer
scenario: in_demo.scenario.yaml
steps:
  # Pull the top drawer open twice (open_drawer_wide calls open_drawer twice):
  # about 23.5 cm.
  - node: open
    call: {program: open_drawer_wide.flow.yaml}
  - node: look
    # Straight at the cabinet from the base turned 0.2 rad, steeper than the
    # pull's look: the block on the top and the drawer's marker in one frame.
    look_at: {pan: -0.2, tilt: 1.0}
  - node: put_in
    demonstrate:
      action: block_into_drawer
      arm: right
      # The block on the cabinet top is out of a top grasp's reach from here
      # (roboflow reach: the right arm reaches the top only with a side
      # grasp, in a 14 cm band behind its front edge); the hand comes at it
      # from in front, pitched 0.4 rad down so that the forearm stays clear
      # of the open drawer's front below it, and lifts it 5.5 cm.
      poses:
        - {relative_to: b1, position: [-0.092, 0.0, 0.044], rpy: [0, 0.4, 0], gripper: open}
        - {relative_to: b1, position: [0.0, 0.0, 0.005], rpy: [0, 0.4, 0], gripper: closed}
        - {relative_to: b1, position: [0.0, 0.0, 0.06], rpy: [0, 0.4, 0], gripper: closed}
        # Over the gap between the drawer's front and the carcass, 17 cm in
        # from the front's face (relative to the drawer, seen through marker
        # 7, so wherever the two pulls left it), then pitched 1.3 rad down to
        # bring the block to 8 cm above the front's middle (about 13 cm over
        # the drawer's floor), let go, and straight up.
        - {relative_to: cabinet.drawer_1, position: [-0.17, 0.0, 0.16], rpy: [0, 0.4, 3.14159265], gripper: closed}
        - {relative_to: cabinet.drawer_1, position: [-0.17, 0.0, 0.08], rpy: [0, 1.3, 3.14159265], gripper: closed}
        - {relative_to: cabinet.drawer_1, position: [-0.17, 0.0, 0.08], rpy: [0, 1.3, 3.14159265], gripper: open}
        - {relative_to: cabinet.drawer_1, position: [-0.17, 0.0, 0.25], rpy: [0, 1.3, 3.14159265], gripper: open}
        # Back and to the right, above the drawer's front: out of the view of
        # the cabinet top's marker card that close_drawer looks for, and a
        # short move from the push's first pose (a hand swung in from the
        # robot's side met the open drawer's side wall on the way).
        - {relative_to: base, position: [0.40, -0.30, 1.0], rpy: [0, 0.6, 0], gripper: open}
  - node: close
    call: {program: close_drawer.flow.yaml}
