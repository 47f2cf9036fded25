roboflow_action: 1
name: block_out_of_drawer
arm: right
similarity: 0.075
effect: {object: b1, relative_to: m3, position: [0.101, 0.2494, 0.0495]}
landmarks:
  m7: {marker: 7}
  b1: {dims: [0.0496, 0.0511, 0.1022]}
  m3: {marker: 3}
steps:
  # pose 1 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [-0.001447, -0.05011, 0.119102], orientation: [0.365455, -0.604178, 0.61305, 0.354375], gripper: open, joints: [-0.472826, 1.130768, -1.578873, -2.24099, 2.507521, -1.888832, -2.084161]}
  # pose 2 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [0.002389, 0.149853, 0.098597], orientation: [0.133091, -0.688964, 0.701279, 0.125791], gripper: open, joints: [-0.397039, -0.130081, -1.304072, -2.152034, 4.617809, -1.858856, -1.225139]}
  # pose 3 stored against landmark 'b1': the nearest perceived landmark to the tool (0.028 m x-y), the one relative_to names
  - {frame: b1, position: [-0.027881, 0.004771, 0.178353], orientation: [0.791847, 0.061223, 0.602253, -0.080756], gripper: open, joints: [-0.483063, 0.027383, -1.389778, -1.386715, 4.410982, -1.617148, -2.069195]}
  # pose 4 stored against landmark 'b1': the nearest perceived landmark to the tool (0.001 m x-y), the one relative_to names
  - {frame: b1, position: [0.000853, -0.000635, 0.034319], orientation: [0.791396, 0.060603, 0.602963, -0.080345], gripper: open, joints: [-0.454588, 0.16401, -1.627591, -1.231594, 4.344051, -1.320978, -2.109627]}
  # pose 5 stored against landmark 'b1': the nearest perceived landmark to the tool (0.002 m x-y), the one relative_to names
  - {frame: b1, position: [0.001463, -0.000671, 0.035733], orientation: [0.792026, 0.060999, 0.60211, -0.080236], gripper: closed, grasp: object, joints: [-0.454632, 0.162419, -1.625955, -1.231563, 4.343882, -1.32108, -2.109666]}
  # pose 6 stored against landmark 'b1': the nearest perceived landmark to the tool (0.001 m x-y), the one relative_to names
  - {frame: b1, position: [0.001376, -0.000508, 0.31601], orientation: [0.792135, 0.060928, 0.602002, -0.080028], gripper: closed, joints: [-0.428515, -0.24383, -1.382786, -1.140474, 4.640203, -1.678004, -2.226491]}
  # pose 7 stored against landmark 'm3': relative_to names 'cabinet', perceived through its marker 3
  - {frame: m3, position: [0.103879, 0.251196, 0.12472], orientation: [0.003837, 0.592253, 0.002681, -0.805739], gripper: closed, joints: [-0.149519, -0.224838, -1.429558, -0.001692, 4.556537, -1.49841, -3.089147]}
  # pose 8 stored against landmark 'm3': relative_to names 'cabinet', perceived through its marker 3
  - {frame: m3, position: [0.099536, 0.250865, 0.085396], orientation: [0.003395, 0.600453, 0.002633, -0.799648], gripper: closed, joints: [-0.149128, -0.170719, -1.429337, -0.00074, 4.556674, -1.464587, -3.088338]}
  # pose 9 stored against landmark 'm3': relative_to names 'cabinet', perceived through its marker 3
  - {frame: m3, position: [0.099478, 0.250814, 0.0863], orientation: [0.003461, 0.599971, 0.002665, -0.800009], gripper: open, joints: [-0.14913, -0.171877, -1.429218, -0.000891, 4.556539, -1.464562, -3.088338]}
  # pose 10 stored against landmark 'm3': relative_to names 'cabinet', perceived through its marker 3
  - {frame: m3, position: [0.105118, 0.251038, 0.13652], orientation: [0.004142, 0.588712, 0.002287, -0.808329], gripper: open, joints: [-0.149143, -0.240971, -1.428656, -0.001175, 4.556058, -1.505652, -3.089297]}
  # pose 11 stored against landmark 'm3': relative_to names 'cabinet', perceived through its marker 3
  - {frame: m3, position: [0.197654, 0.251811, 0.146853], orientation: [0.003441, 0.477147, 0.002095, -0.878814], gripper: open, joints: [-0.594072, -0.221211, -1.402482, -1.186199, 4.443201, -1.412662, -2.327427]}
  # pose 12 stored against landmark 'm3': relative_to names 'cabinet', perceived through its marker 3
  - {frame: m3, position: [0.34621, 0.403063, 0.094047], orientation: [0.003964, 0.244957, 0.001264, -0.969525], gripper: open, joints: [-1.110036, -0.102303, -1.507343, -2.000988, 3.817155, -1.16697, -1.825326]}
  # pose 13 stored against landmark 'm3': relative_to names 'cabinet', perceived through its marker 3
  - {frame: m3, position: [0.345109, 0.402603, -0.136295], orientation: [0.004671, -0.002213, 0.00015, -0.999987], gripper: open, joints: [-1.198019, 0.63414, -1.846383, -1.757088, 2.380153, -0.893039, -1.43516]}
  # pose 14 stored against landmark 'm3': relative_to names 'cabinet', perceived through its marker 3
  - {frame: m3, position: [0.545027, 0.404609, -0.13693], orientation: [0.004445, -0.002522, 0.000174, -0.999987], gripper: open, joints: [-1.605026, 0.771868, -2.23305, -2.165757, 2.187584, -1.026564, -1.601136]}
