roboflow_demo: 1
name: block_out_of_drawer
scenario: out_demo.scenario.yaml
steps:
  # Pull the top drawer to the slide's end (0.30 m) in one action.
  - node: open
    call: {program: open_drawer_full.flow.yaml}
  - node: look
    # Straight at the cabinet from the base turned 0.2 rad, steep: the block
    # on the drawer's floor, the marker card on the top and the drawer's
    # marker in one frame.
    look_at: {pan: -0.2, tilt: 1.0}
  - node: take_out
    demonstrate:
      action: block_out_of_drawer
      arm: right
      poses:
        # From the pull's last pose (the hand 12 cm in front of the pulled-out
        # front, at the handle's height, rolled): unrolled and pitched down
        # where it is, then up over the front's top edge, relative to the
        # drawer (its marker 7). One move from the handle to above the block
        # went through the front (the planner lets the hand touch a drawer)
        # and pushed the drawer 7-10 cm back in.
        - {relative_to: cabinet.drawer_1, position: [0.12, 0.0, 0.0], rpy: [0, 0.5, 3.14159265], gripper: open}
        - {relative_to: cabinet.drawer_1, position: [0.10, 0.0, 0.20], rpy: [0, 1.2, 3.14159265], gripper: open}
        # Down to the block from above, pitched 1.3 rad (at 1.2 the forearm
        # met the front; at 1.4 and 1.5 the place below had no IK solution),
        # closed 1.3 cm below its top (a real grasp: grasp object), lifted
        # 28 cm, clear of the cabinet top's front edge.
        - {relative_to: b1, position: [-0.03, 0.0, 0.18], rpy: [0, 1.3, 0], gripper: open}
        - {relative_to: b1, position: [0.0, 0.0, 0.037], rpy: [0, 1.3, 0], gripper: open}
        - {relative_to: b1, position: [0.0, 0.0, 0.037], rpy: [0, 1.3, 0], gripper: closed}
        - {relative_to: b1, position: [0.0, 0.0, 0.317], rpy: [0, 1.3, 0], gripper: closed}
        # Onto the cabinet top near its front edge, at the same pitch (the
        # block stays upright), relative to the cabinet (its marker card 3):
        # its centre 5 cm behind the edge, 15 cm right of the middle, let go
        # 5 mm up; then up and back.
        - {relative_to: cabinet, position: [0.20, 0.15, 0.882], rpy: [0, 1.3, 3.14159265], gripper: closed}
        - {relative_to: cabinet, position: [0.20, 0.15, 0.842], rpy: [0, 1.3, 3.14159265], gripper: closed}
        - {relative_to: cabinet, position: [0.20, 0.15, 0.842], rpy: [0, 1.3, 3.14159265], gripper: open}
        - {relative_to: cabinet, position: [0.20, 0.15, 0.892], rpy: [0, 1.3, 3.14159265], gripper: open}
        - {relative_to: cabinet, position: [0.30, 0.15, 0.902], rpy: [0, 1.0, 3.14159265], gripper: open}
        # Out to the right of the pulled-out drawer (its side is 0.225 m
        # right of the middle), down beside it, then in front of it at the
        # push's height, 0.3 m right of the middle: close_drawer's first move
        # is then a short one (from out to the right above the drawer, base
        # (0.40, -0.30, 1.0), the push's first move was obstructed, the tool
        # stopped 0.29 m from its target).
        - {relative_to: cabinet, position: [0.45, 0.30, 0.85], rpy: [0, 0.5, 3.14159265], gripper: open}
        - {relative_to: cabinet, position: [0.45, 0.30, 0.62], rpy: [0, 0, 3.14159265], gripper: open}
        - {relative_to: cabinet, position: [0.65, 0.30, 0.62], rpy: [0, 0, 3.14159265], gripper: open}
  - node: close
    call: {program: close_drawer.flow.yaml}
