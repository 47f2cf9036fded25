roboflow_scenario: 1
name: broken
robot: {torso: 0.5}
