roboflow_demo: 1
name: top_pick
scenario: demo.scenario.yaml
steps:
  - node: look_down
    look_at: {pan: 0.0, tilt: 0.9}
  - node: pick_top
    demonstrate:
      action: cup_top
      arm: right
      poses:
        # First up and back, clear of the table (more than 0.3 m from the
        # cup, so recorded relative to the base): after a side pick that
        # stopped in front of the cup, the way to the top approach then
        # does not sweep the hand through the cup.
        - {relative_to: c1, position: [-0.16, -0.26, 0.3], rpy: [0, 1.0, 0], gripper: open}
        # A top grasp: the hand straight down, the fingers closing front to
        # back 2 cm below the rim, under the rolled lip (the open gripper's
        # 9 cm clear the 7 cm rim by 1 cm a side), then lifts it 12 cm.
        - {relative_to: c1, position: [0.0, 0.0, 0.15], rpy: [1.5708, 1.5708, 0], gripper: open}
        - {relative_to: c1, position: [0.0, 0.0, 0.03], rpy: [1.5708, 1.5708, 0], gripper: closed}
        - {relative_to: c1, position: [0.0, 0.0, 0.15], rpy: [1.5708, 1.5708, 0], gripper: closed}
