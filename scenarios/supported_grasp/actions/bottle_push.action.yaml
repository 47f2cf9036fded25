roboflow_action: 1
name: bottle_push
arm: left
similarity: 0.075
landmarks:
  bottle: {dims: [0.0691, 0.0694, 0.2022]}
steps:
  - {frame: bottle, position: [0.000407, 0.119685, 0.048684], orientation: [0.764742, 0.000121, 0.644336, -0.000116], gripper: closed, grasp: none, joints: [-0.456841, 0.351352, -0.725569, -1.477272, -2.272062, -2.16002, -2.581931]}
  - {frame: bottle, position: [0.000173, 0.119984, -0.042518], orientation: [0.763897, -8.7e-05, 0.645338, -7.6e-05], gripper: closed, joints: [-0.486245, 0.513661, -0.800147, -1.493342, -2.380794, -2.029501, -2.626999]}
  - {frame: bottle, position: [0.001793, -0.017235, -0.034128], orientation: [0.770068, -0.001916, 0.63794, 0.004959], gripper: closed, joints: [-0.671982, 0.462844, -0.788084, -1.379258, -2.345696, -1.953528, -2.880037]}
  - {frame: bottle, position: [0.000372, 0.060354, 0.149474], orientation: [0.765468, -0.000544, 0.643473, 0.000297], gripper: closed, joints: [-0.547032, 0.105933, -0.750561, -1.339849, -2.066768, -2.177055, -2.621355]}
