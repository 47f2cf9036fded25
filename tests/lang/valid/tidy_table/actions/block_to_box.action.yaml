roboflow_action: 1
name: block_to_box             # [a-z][a-z0-9_]*; the file is <name>.action.yaml
arm: right                     # right | left: the arm every step uses unless a step says otherwise
similarity: 0.075              # max dissimilarity (m) for a landmark match; default 0.075
landmarks:                     # what the demonstration saw, by local name
  block: {dims: [0.05, 0.05, 0.05]}   # bounding box of the demo object, m, see §2
  box:   {dims: [0.22, 0.30, 0.12]}
  handle: {marker: 7}                 # a fiducial marker, matched by id
steps:
  - frame: block               # a landmark name, or "base" (robot base frame)
    position: [-0.12, 0.0, 0.03]        # tool-frame origin in that frame, m
    orientation: [1, 0, 0, 0]           # tool-frame orientation, quaternion w x y z
    gripper: open              # open | closed: the state after reaching the pose
    joints: [-0.4, 0.3, -1.2, -1.6, 0.0, -0.9, 0.0]   # demonstrated arm joints (7), used to seed IK; optional
  - {frame: block, position: [0, 0, 0.0], orientation: [1, 0, 0, 0], gripper: closed}
  - {frame: box, position: [0, 0, 0.20], orientation: [0.7071, 0, 0.7071, 0], gripper: closed}
  - {frame: box, position: [0, 0, 0.20], orientation: [0.7071, 0, 0.7071, 0], gripper: open}
  - {frame: base, arm: right, position: [0.4, -0.5, 0.9], orientation: [1, 0, 0, 0], gripper: open}
