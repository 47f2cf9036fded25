roboflow_action: 1
name: block_into_drawer
arm: right
similarity: 0.075
landmarks:
  b1: {dims: [0.0501, 0.0502, 0.052]}
  m7: {marker: 7}
steps:
  # pose 1 stored against landmark 'b1': the nearest perceived landmark to the tool (0.091 m x-y), the one relative_to names
  - {frame: b1, position: [-0.091264, 0.001016, 0.042771], orientation: [0.980097, -0.000109, 0.198516, 0.000579], gripper: open, joints: [-0.262008, 0.126208, -1.341488, -1.135773, 3.535826, -0.991232, -2.063459]}
  # pose 2 stored against landmark 'b1': the nearest perceived landmark to the tool (0.001 m x-y), the one relative_to names
  - {frame: b1, position: [0.000621, 0.001067, 0.003231], orientation: [0.980048, -0.000183, 0.198759, 0.000689], gripper: closed, grasp: object, joints: [-0.070947, 0.121347, -1.327187, -0.552319, 3.653286, -0.617347, -2.263043]}
  # pose 3 stored against landmark 'b1': the nearest perceived landmark to the tool (0.001 m x-y), the one relative_to names
  - {frame: b1, position: [0.000924, 0.00021, 0.059594], orientation: [0.980175, 0.000195, 0.198133, -4.0e-05], gripper: closed, joints: [-0.073604, 0.044572, -1.304768, -0.561433, 3.737653, -0.679279, -2.343548]}
  # pose 4 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [-0.000447, 0.110851, -0.170481], orientation: [0.390632, -0.591098, 0.587264, 0.391319], gripper: closed, joints: [-0.178029, 0.168401, -1.418901, -1.237877, 3.429066, -1.123998, -1.883668]}
  # pose 5 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [0.000912, 0.002522, -0.171227], orientation: [0.097669, -0.702409, 0.698455, 0.096138], gripper: closed, joints: [0.027089, 0.122483, -1.348524, -0.560155, 4.309324, -1.355734, -2.553843]}
  # pose 6 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [0.000447, 0.00177, -0.170966], orientation: [0.097033, -0.702296, 0.698732, 0.095594], gripper: open, joints: [0.028057, 0.123232, -1.348648, -0.5587, 4.310525, -1.355702, -2.55448]}
  # pose 7 stored against landmark 'm7': relative_to names 'cabinet.drawer_1', perceived through its marker 7
  - {frame: m7, position: [-0.000902, 0.203337, -0.17038], orientation: [0.097465, -0.702002, 0.698814, 0.096704], gripper: open, joints: [0.092385, -0.176111, -1.283469, -0.387547, 4.387896, -1.59788, -2.682675]}
  # pose 8 stored against the base: relative_to: base
  - {frame: base, position: [0.399934, -0.300069, 0.99997], orientation: [0.955349, -2.0e-05, 0.29548, -9.2e-05], gripper: open, joints: [-1.005319, -0.256684, -0.868911, -2.225614, 4.416041, -1.659367, -1.932413]}
