roboflow_demo: 1
name: stack_one_cup
scenario: demo.scenario.yaml
steps:
  - node: look_down
    look_at: {pan: 0.0, tilt: 0.9}
  - node: stack_cup
    demonstrate:
      action: cup_into_cup
      arm: right
      poses:
        # A top grasp: the hand points straight down, its fingers closing
        # along the robot's x (one in front of the cup, one behind it), 2 cm
        # below the rim, under the rolled lip. The 9 cm open gripper clears
        # the 7 cm rim by 1 cm on each side.
        - {relative_to: c1, position: [0.0, 0.0, 0.15], rpy: [1.5708, 1.5708, 0], gripper: open}
        - {relative_to: c1, position: [0.0, 0.0, 0.03], rpy: [1.5708, 1.5708, 0], gripper: closed}
        # Lifted high enough that the held cup's bottom clears a stack of
        # four on the way, then over the stack and down until the held
        # cup's bottom is 2.5 cm above the top cup's rim; opened there it
        # drops and nests.
        - {relative_to: c1, position: [0.0, 0.0, 0.22], rpy: [1.5708, 1.5708, 0], gripper: closed}
        - {relative_to: c3, position: [0.0, 0.0, 0.22], rpy: [1.5708, 1.5708, 0], gripper: closed}
        - {relative_to: c3, position: [0.0, 0.0, 0.155], rpy: [1.5708, 1.5708, 0], gripper: closed}
        - {relative_to: c3, position: [0.0, 0.0, 0.155], rpy: [1.5708, 1.5708, 0], gripper: open}
        - {relative_to: c3, position: [0.0, 0.0, 0.25], rpy: [1.5708, 1.5708, 0], gripper: open}
        # Out of the way, so that the next look sees the table: more than
        # 0.3 m from every landmark, so it is recorded relative to the base.
        - {relative_to: c3, position: [-0.18, -0.42, 0.3], rpy: [0, 1.0, 0], gripper: open}
