roboflow_demo: 1
name: right_pick
scenario: demo.scenario.yaml
steps:
  - node: look_down
    look_at: {pan: 0.0, tilt: 0.9}
  - node: pick_right
    demonstrate:
      action: bottle_pick
      arm: right
      poses:
        # A side grasp with the right hand: in from 15 cm on the robot's side
        # of the bottle, pitched 0.3 rad down, the fingers closing left-right
        # 2 cm below the body's middle, then a 8 cm lift.
        - {relative_to: bottle, position: [-0.15, 0.0, -0.02], rpy: [0, 0.3, 0], gripper: open}
        - {relative_to: bottle, position: [0.0, 0.0, -0.02], rpy: [0, 0.3, 0], gripper: closed}
        - {relative_to: bottle, position: [0.0, 0.0, 0.06], rpy: [0, 0.3, 0], gripper: closed}
