roboflow_demo: 1
name: left_push
scenario: push_demo.scenario.yaml
steps:
  - node: clear_left
    demonstrate:
      action: left_clear
      arm: left
      poses:
        # The closed left hand raised to the left of the head, out of the
        # camera's view of the table and out of the right arm's way (the
        # untucked left arm stops a right pick reaching left of 25 cm and
        # hides a bottle beyond 42 cm), held the way the push holds it.
        - {relative_to: base, position: [0.40, 0.55, 1.20], rpy: [0, 0.5, 0.3], gripper: closed, grasp: none}
  - node: look_down
    look_at: {pan: 0.5, tilt: 0.9}
  - node: push_left
    demonstrate:
      action: bottle_push
      arm: left
      poses:
        # A push with the side of the closed left hand, pointing forward
        # (turned 0.3 rad to the left, pitched 0.5 rad down), so that the
        # wrist and forearm stay behind the bottle: first well to its left
        # and above it, then beside it (10 cm from its axis), down until the
        # fingertips are 2.5 cm above the table (a push higher than about
        # 4 cm tips a bottle over), 13 cm towards the robot's right, then up
        # and back, and the hand raised out of the way again.
        - {relative_to: bottle, position: [-0.05, 0.22, 0.15], rpy: [0, 0.5, 0.3], gripper: closed, grasp: none}
        - {relative_to: bottle, position: [0.0, 0.10, 0.10], rpy: [0, 0.5, 0.3], gripper: closed}
        - {relative_to: bottle, position: [0.0, 0.10, -0.075], rpy: [0, 0.5, 0.3], gripper: closed}
        - {relative_to: bottle, position: [0.0, -0.03, -0.075], rpy: [0, 0.5, 0.3], gripper: closed}
        - {relative_to: bottle, position: [-0.10, 0.05, 0.15], rpy: [0, 0.5, 0.3], gripper: closed}
        - {relative_to: base, position: [0.40, 0.55, 1.20], rpy: [0, 0.5, 0.3], gripper: closed}
