roboflow_demo: 1
name: search_demo
scenario: demo.scenario.yaml
steps:
  - node: look_ahead
    look_at: {pan: 0.0, tilt: 0.9}
  - node: pick_ahead
    demonstrate:
      action: pick_right
      arm: right
      poses:
        # The blocks_in_box grasp: the hand comes down at the block from
        # above and in front, tilted 1 rad down from the horizontal, the
        # fingers closing across it, then lifts it 15 cm off the table.
        - {relative_to: b1, position: [-0.08, 0.0, 0.18], rpy: [0, 1.0, 0], gripper: open}
        - {relative_to: b1, position: [0.0, 0.0, 0.015], rpy: [0, 1.0, 0], gripper: closed}
        - {relative_to: b1, position: [0.0, 0.0, 0.15], rpy: [0, 1.0, 0], gripper: closed}
  # The head turned left: b2, out of the first look's view, is in this one.
  - node: look_left
    look_at: {pan: 0.9, tilt: 0.8}
  - node: pick_left
    demonstrate:
      action: pick_left
      arm: left
      poses:
        # The same grasp with the left hand.
        - {relative_to: b2, position: [-0.08, 0.0, 0.18], rpy: [0, 1.0, 0], gripper: open}
        - {relative_to: b2, position: [0.0, 0.0, 0.015], rpy: [0, 1.0, 0], gripper: closed}
        - {relative_to: b2, position: [0.0, 0.0, 0.15], rpy: [0, 1.0, 0], gripper: closed}
