roboflow_action: 1
name: block_into_drawer
arm: right
similarity: 0.075
landmarks:
  b1: {dims: [0.051, 0.0566, 0.0518]}
  m7: {marker: 7}
steps:
  # pose 1 stored against landmark 'b1': the nearest perceived landmark to the tool (0.089 m x-y), the one relative_to names
  - {frame: b1, position: [-0.087046, 0.016396, 0.043723], orientation: [0.975265, 0.020083, 0.196926, -0.098364], gripper: open, joints: [-0.497643, 0.161905, -1.315702, -1.303982, 3.483276, -1.116641, -2.030711]}
  # pose 2 stored against landmark 'b1': the nearest perceived landmark to the tool (0.003 m x-y), the one relative_to names
  - {frame: b1, position: [0.002794, -0.000614, 0.002897], orientation: [0.975149, 0.019637, 0.198046, -0.097345], gripper: closed, grasp: object, joints: [-0.358264, 0.166604, -1.309581, -0.835128, 3.522435, -0.788594, -2.141068]}
  # pose 3 stored against landmark 'b1': the nearest perceived landmark to the tool (0.003 m x-y), the one relative_to names
  - {frame: b1, position: [0.003022, -0.001436, 0.059572], orientation: [0.975257, 0.020059, 0.197146, -0.098002], gripper: closed, joints: [-0.358833, 0.084868, -1.286348, -0.841809, 3.611852, -0.843063, -2.209535]}
  # pose 4 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [-0.002079, 0.109793, -0.170181], orientation: [0.387669, -0.594987, 0.583264, 0.394343], gripper: closed, joints: [-0.379046, 0.203575, -1.375746, -1.301483, 3.390085, -1.186416, -1.9005]}
  # pose 5 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [0.000471, 0.035334, -0.171871], orientation: [0.098475, -0.706748, 0.693562, 0.098897], gripper: closed, joints: [-0.205254, 0.109523, -1.277194, -0.695646, 4.246154, -1.451968, -2.48077]}
  # pose 6 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [0.000178, 0.030522, -0.170725], orientation: [0.096269, -0.707169, 0.693811, 0.096282], gripper: open, joints: [-0.204165, 0.115603, -1.277611, -0.693926, 4.246642, -1.451982, -2.480678]}
  # pose 7 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [-0.003485, 0.202499, -0.170147], orientation: [0.096884, -0.706731, 0.693977, 0.097677], gripper: open, joints: [-0.151026, -0.145465, -1.210177, -0.549168, 4.326901, -1.651349, -2.583802]}
  # pose 8 stored against the base: relative_to: base
  - {frame: base, position: [0.399939, -0.300089, 0.999963], orientation: [0.955346, 1.6e-05, 0.295489, -7.3e-05], gripper: open, joints: [-0.973058, -0.211937, -0.824417, -2.231638, 4.402089, -1.730228, -1.95483]}
