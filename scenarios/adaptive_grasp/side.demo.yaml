roboflow_demo: 1
name: side_pick
scenario: demo.scenario.yaml
steps:
  - node: look_down
    look_at: {pan: 0.0, tilt: 0.9}
  - node: pick_side
    demonstrate:
      action: cup_side
      arm: right
      poses:
        # A side grasp: the hand comes in from 16 cm on the robot's side of the cup,
        # pitched 0.35 rad down (a level hand this low would put the
        # forearm in the table), the fingers closing left-right 2 cm above
        # the cup's middle, then lifts it 10 cm.
        - {relative_to: c1, position: [-0.16, 0.0, 0.02], rpy: [0, 0.35, 0], gripper: open}
        - {relative_to: c1, position: [0.0, 0.0, 0.02], rpy: [0, 0.35, 0], gripper: closed}
        - {relative_to: c1, position: [0.0, 0.0, 0.12], rpy: [0, 0.35, 0], gripper: closed}
