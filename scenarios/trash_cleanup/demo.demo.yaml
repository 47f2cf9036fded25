roboflow_demo: 1
name: throw_cup
scenario: demo.scenario.yaml
steps:
  - node: look_down
    look_at: {pan: 0.0, tilt: 0.9}
  - node: throw_cup
    demonstrate:
      action: cup_to_trash
      arm: right
      poses:
        # The pick: adaptive_grasp's side grasp. The hand comes in from 16 cm
        # on the robot's side of the cup, pitched 0.35 rad down, the fingers
        # closing left-right 2 cm above the cup's middle, then lifts it 14 cm.
        - {relative_to: c1, position: [-0.16, 0.0, 0.02], rpy: [0, 0.35, 0], gripper: open}
        - {relative_to: c1, position: [0.0, 0.0, 0.02], rpy: [0, 0.35, 0], gripper: closed}
        - {relative_to: c1, position: [0.0, 0.0, 0.16], rpy: [0, 0.35, 0], gripper: closed}
        # The drop: over the table's right edge, then over the trash can
        # beside the table (its centre is 0.28 m nearer and 0.52 m to the
        # right of the cup, its rim at 0.45 m), the cup's bottom ~12 cm above
        # the rim; let go, and lift the hand 30 cm out of the head camera's
        # view of the table. These poses are more than 0.3 m from the cup, so
        # the recorder stores them in the base frame: the trash can stands at
        # the same place beside every table's location.
        - {relative_to: c1, position: [-0.16, -0.32, 0.16], rpy: [0, 0.35, -0.8], gripper: closed}
        - {relative_to: c1, position: [-0.28, -0.52, -0.15], rpy: [0, 0.35, -0.8], gripper: closed}
        - {relative_to: c1, position: [-0.28, -0.52, -0.15], rpy: [0, 0.35, -0.8], gripper: open}
        - {relative_to: c1, position: [-0.28, -0.52, 0.15], rpy: [0, 0.35, -0.8], gripper: open}
