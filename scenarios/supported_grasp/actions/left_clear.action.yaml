roboflow_action: 1
name: left_clear
arm: left
similarity: 0.075
landmarks: {}
steps:
  # pose 1 stored against the base: relative_to: base
  - {frame: base, position: [0.399947, 0.550071, 1.200028], orientation: [0.958038, -0.037025, 0.244581, 0.144818], gripper: closed, grasp: none, joints: [1.521162, -0.52176, 1.10649, -1.73795, 1.686824, -1.077348, 2.320833]}
