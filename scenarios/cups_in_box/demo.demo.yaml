roboflow_demo: 1
name: put_cups_in_box
scenario: demo.scenario.yaml
steps:
  - node: stack
    call: {program: ../stack_cups/stack_cups.flow.yaml}
  - node: look_down
    look_at: {pan: 0.0, tilt: 0.9}
  - node: put_stack
    demonstrate:
      action: stack_to_box
      arm: right
      poses:
        # A side grasp of the stack's lowest cup (the others sit in it), low
        # on the stack, the hand pitched 0.35 rad down as adaptive_grasp's
        # side pick. The hand comes down on the stack from above, the open
        # fingers either side of it: an approach from in front would be
        # nearest to the stack's front wall, which perception can split off
        # as an object of its own, and the recorder would use it as the
        # step's landmark.
        - {relative_to: c2, position: [0.0, 0.0, 0.17], rpy: [0, 0.35, 0], gripper: open}
        - {relative_to: c2, position: [0.0, 0.0, -0.015], rpy: [0, 0.35, 0], gripper: closed}
        - {relative_to: c2, position: [0.0, 0.0, 0.18], rpy: [0, 0.35, 0], gripper: closed}
        # Over the box, the stack's bottom ~3 cm above the rim; let go.
        - {relative_to: bin, position: [0.0, 0.0, 0.17], rpy: [0, 0.35, 0], gripper: closed}
        - {relative_to: bin, position: [0.0, 0.0, 0.17], rpy: [0, 0.35, 0], gripper: open}
        - {relative_to: bin, position: [-0.3, -0.15, 0.35], rpy: [0, 1.0, 0], gripper: open}
