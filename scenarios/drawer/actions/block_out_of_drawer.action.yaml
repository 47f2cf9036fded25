roboflow_action: 1
name: block_out_of_drawer
arm: right
similarity: 0.075
effect: {object: b1, relative_to: m3, position: [0.102, 0.248, 0.0494]}
landmarks:
  m7: {marker: 7}
  b1: {dims: [0.0494, 0.0494, 0.1024]}
  m3: {marker: 3}
steps:
  # pose 1 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [0.000579, -0.052696, 0.118928], orientation: [0.359655, -0.604429, 0.611557, 0.362371], gripper: open, joints: [-0.471908, 1.145496, -1.58409, -2.24857, 2.48943, -1.892707, -2.092991]}
  # pose 2 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [0.001668, 0.147378, 0.099129], orientation: [0.128107, -0.691964, 0.697868, 0.133249], gripper: open, joints: [-0.416703, -0.272353, -1.416661, -2.159403, 4.679195, -1.68433, -1.195189]}
  # pose 3 stored against landmark 'b1': the nearest perceived landmark to the tool (0.028 m x-y), the one relative_to names
  - {frame: b1, position: [-0.02798, 0.005112, 0.17829], orientation: [0.79186, 0.061163, 0.602238, -0.08078], gripper: open, joints: [-0.49627, -0.069237, -1.530029, -1.40459, 4.531113, -1.503194, -2.025375]}
  # pose 4 stored against landmark 'b1': the nearest perceived landmark to the tool (0.001 m x-y), the one relative_to names
  - {frame: b1, position: [0.000727, -0.000209, 0.034298], orientation: [0.7914, 0.060553, 0.602972, -0.080272], gripper: open, joints: [-0.459202, 0.144461, -1.662612, -1.253745, 4.366831, -1.301929, -2.084641]}
  # pose 5 stored against landmark 'b1': the nearest perceived landmark to the tool (0.001 m x-y), the one relative_to names
  - {frame: b1, position: [0.001363, -0.000311, 0.035694], orientation: [0.792026, 0.060998, 0.60211, -0.080233], gripper: closed, grasp: object, joints: [-0.459325, 0.142974, -1.660859, -1.253586, 4.366546, -1.302098, -2.084698]}
  # pose 6 stored against landmark 'b1': the nearest perceived landmark to the tool (0.001 m x-y), the one relative_to names
  - {frame: b1, position: [0.001181, -0.000115, 0.315959], orientation: [0.792131, 0.060953, 0.602008, -0.079999], gripper: closed, joints: [-0.437772, -0.262956, -1.412962, -1.162637, 4.673842, -1.657526, -2.208619]}
  # pose 7 stored against landmark 'm3': relative_to names 'cabinet', perceived through its marker 3
  - {frame: m3, position: [0.103852, 0.251226, 0.124728], orientation: [0.003865, 0.592249, 0.002706, -0.805741], gripper: closed, joints: [-0.14953, -0.224869, -1.463902, -0.001808, 4.590899, -1.498389, -3.089132]}
  # pose 8 stored against landmark 'm3': relative_to names 'cabinet', perceived through its marker 3
  - {frame: m3, position: [0.099503, 0.250913, 0.085404], orientation: [0.00341, 0.600443, 0.00265, -0.799656], gripper: closed, joints: [-0.149135, -0.170736, -1.463718, -0.000802, 4.591056, -1.464561, -3.088347]}
  # pose 9 stored against landmark 'm3': relative_to names 'cabinet', perceived through its marker 3
  - {frame: m3, position: [0.099446, 0.250873, 0.086302], orientation: [0.003464, 0.599966, 0.002669, -0.800014], gripper: open, joints: [-0.149137, -0.171891, -1.46363, -0.000917, 4.590954, -1.464535, -3.088348]}
  # pose 10 stored against landmark 'm3': relative_to names 'cabinet', perceived through its marker 3
  - {frame: m3, position: [0.105086, 0.251119, 0.136516], orientation: [0.004123, 0.588713, 0.002267, -0.808328], gripper: open, joints: [-0.149148, -0.240985, -1.463192, -0.001133, 4.590598, -1.505625, -3.089306]}
  # pose 11 stored against landmark 'm3': relative_to names 'cabinet', perceived through its marker 3
  - {frame: m3, position: [0.197628, 0.251873, 0.146852], orientation: [0.003444, 0.477139, 0.002098, -0.878819], gripper: open, joints: [-0.596561, -0.241106, -1.437094, -1.18562, 4.473891, -1.388364, -2.321042]}
  # pose 12 stored against landmark 'm3': relative_to names 'cabinet', perceived through its marker 3
  - {frame: m3, position: [0.346165, 0.403119, 0.094044], orientation: [0.003951, 0.244968, 0.001263, -0.969522], gripper: open, joints: [-1.111385, -0.138798, -1.54053, -2.000583, 3.820717, -1.138413, -1.786536]}
  # pose 13 stored against landmark 'm3': relative_to names 'cabinet', perceived through its marker 3
  - {frame: m3, position: [0.34508, 0.402685, -0.136285], orientation: [0.004657, -0.002209, 0.00016, -0.999987], gripper: open, joints: [-1.188078, 0.598817, -1.880501, -1.75948, 2.382328, -0.92466, -1.392994]}
  # pose 14 stored against landmark 'm3': relative_to names 'cabinet', perceived through its marker 3
  - {frame: m3, position: [0.545007, 0.404677, -0.136934], orientation: [0.004435, -0.002511, 0.000171, -0.999987], gripper: open, joints: [-1.575293, 0.735261, -2.254523, -2.171581, 2.179671, -1.074224, -1.562472]}
