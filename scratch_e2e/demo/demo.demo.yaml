roboflow_demo: 1
name: put_block_in_box
scenario: demo.scenario.yaml
steps:
  - node: look_down
    look_at: {pan: 0.0, tilt: 0.9}
  - node: put_block
    demonstrate:
      action: block_to_box
      arm: right
      poses:
        # The hand comes down at the block from above and in front, tilted
        # 1 rad down from the horizontal, the fingers closing across it.
        - {relative_to: b1, position: [-0.08, 0.0, 0.18], rpy: [0, 1.0, 0], gripper: open}
        - {relative_to: b1, position: [0.0, 0.0, 0.015], rpy: [0, 1.0, 0], gripper: closed}
        - {relative_to: b1, position: [0.0, 0.0, 0.15], rpy: [0, 1.0, 0], gripper: closed}
        # Over the box the wrist turns 1.5 rad about the approach axis, so the
        # block falls on an edge and tumbles: blocks dropped flat at the same
        # spot stack up and rise over the rim.
        - {relative_to: bin, position: [0.0, 0.0, 0.13], rpy: [1.5, 1.0, 0], gripper: closed}
        - {relative_to: bin, position: [0.0, 0.0, 0.13], rpy: [1.5, 1.0, 0], gripper: open}
        # Out of the way, so that the next look sees the table: more than
        # 0.3 m from every landmark, so it is recorded relative to the base.
        - {relative_to: bin, position: [-0.3, -0.15, 0.35], rpy: [0, 1.0, 0], gripper: open}
