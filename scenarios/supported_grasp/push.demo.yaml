roboflow_demo: 1
name: left_push
scenario: demo.scenario.yaml
steps:
  - node: look_down
    look_at: {pan: 0.0, tilt: 0.9}
  - node: push_left
    demonstrate:
      action: bottle_push
      arm: left
      poses:
        # A push with the closed left hand: down beside the bottle on its
        # left (12 cm from its axis, the hand pointing down, its fingertips 6 cm above the table), then 14 cm towards
        # the robot's right, low so the bottle slides instead of tipping, and
        # up and away.
        - {relative_to: bottle, position: [0.0, 0.12, 0.05], rpy: [0, 1.4, 0], gripper: closed, grasp: none}
        - {relative_to: bottle, position: [0.0, 0.12, -0.04], rpy: [0, 1.4, 0], gripper: closed, grasp: none}
        - {relative_to: bottle, position: [0.0, -0.02, -0.04], rpy: [0, 1.4, 0], gripper: closed, grasp: none}
        - {relative_to: bottle, position: [0.0, 0.06, 0.15], rpy: [0, 1.4, 0], gripper: closed, grasp: none}
