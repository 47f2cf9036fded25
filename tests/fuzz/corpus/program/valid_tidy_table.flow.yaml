# The first example of docs/language.md.
roboflow: 1
name: tidy_table
description: Keep putting blocks into the box until none is left.
main: main
graphs:
  main:
    start: look
    nodes:
      look:
        look_at: {pan: 0.0, tilt: 0.9}
        next: put
      put:
        manipulate: {action: block_to_box}
        outputs: {success: look, not_found: finished, unreachable: gave_up, failure: gave_up}
      finished: success
      gave_up: failure
#file ../all_forms/all_forms.flow.yaml
# Every form the format allows: each node kind, next and outputs: {done: X},
# calls of a local graph, an import (its main graph) and import.graph, a
# navigate by location and by pose, a similarity override, another actions
# folder, flow and block style, quoted terminals.
roboflow: 1
name: all_forms
description: "Tidy the table: scan, fetch, and drop into the trash."
main: main
actions: moves
imports: [../drawer/drawer.flow.yaml]
graphs:
  main:
    start: scan
    nodes:
      scan: {call: scan_table, outputs: {success: fetch, failure: give_up}}
      fetch:
        manipulate: {action: pick_block, similarity: 0.1}
        outputs:
          success: to_trash
          not_found: open_drawer
          unreachable: give_up
          failure: scan
      open_drawer: {call: drawer, outputs: {success: pull_again, failure: give_up}}
      pull_again: {call: drawer.open_drawer, outputs: {success: scan, failure: give_up}}
      to_trash:
        navigate: {to: trash}
        outputs: {success: drop, failure: give_up}
      drop:
        manipulate: {action: drop_block}
        outputs: {success: home, not_found: home, unreachable: home, failure: home}
      home:
        navigate: {pose: [0.0, -0.5, 3.1416]}
        outputs: {success: finished, failure: give_up}
      finished: 'success'
      give_up: "failure"
  scan_table:
    start: left
    nodes:
      left:
        look_at: {pan: 0.6, tilt: 0.9}
        outputs: {done: right}
      right: {look_at: {pan: -0.6, tilt: 0.9}, next: seen}
      seen: success
#file ../all_forms/moves/drop_block.action.yaml
roboflow_action: 1
name: drop_block
arm: right
landmarks:
  block: {dims: [0.05, 0.05, 0.05]}
steps:
  - {frame: block, position: [0, 0, 0.1], orientation: [0.7071, 0, 0.7071, 0], gripper: open}
  - {frame: block, position: [0, 0, 0.0], orientation: [0.7071, 0, 0.7071, 0], gripper: closed}
#file ../all_forms/moves/pick_block.action.yaml
roboflow_action: 1
name: pick_block
arm: right
landmarks:
  block: {dims: [0.05, 0.05, 0.05]}
steps:
  - {frame: block, position: [0, 0, 0.1], orientation: [0.7071, 0, 0.7071, 0], gripper: open}
  - {frame: block, position: [0, 0, 0.0], orientation: [0.7071, 0, 0.7071, 0], gripper: closed}
#file ../blocks_in_box/actions/block_to_box.action.yaml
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
#file ../blocks_in_box/blocks_in_box.flow.yaml
roboflow: 1                      # format version, required, integer 1
name: blocks_in_box              # required, [a-z][a-z0-9_]*
description: Put every block on the table into the box.   # optional
main: main                       # required: the entry graph
actions: actions/                # optional: folder of *.action.yaml files,
                                 # relative to this file (default "actions/")
imports:                         # optional: other program files
  - ../drawer/drawer.flow.yaml
graphs:
  main:
    start: look_down             # the start terminal's one output
    nodes:
      look_down:
        look_at: {pan: 0.0, tilt: 0.9}
        next: put_block          # single-output shorthand for  outputs: {done: X}
      put_block:
        manipulate: {action: block_to_box}
        outputs: {success: look_down, not_found: done, unreachable: stuck, failure: stuck}
      done: success              # a success terminal
      stuck: failure             # a failure terminal
#file ../drawer/actions/pull_handle.action.yaml
roboflow_action: 1
name: pull_handle
arm: right
landmarks:
  handle: {marker: 7}
steps:
  - {frame: handle, position: [0, 0, 0.10], orientation: [0.7071, 0, 0.7071, 0], gripper: open}
  - {frame: handle, position: [0, 0, 0.01], orientation: [0.7071, 0, 0.7071, 0], gripper: closed}
  - {frame: handle, position: [0, 0, 0.25], orientation: [0.7071, 0, 0.7071, 0], gripper: closed}
  - {frame: handle, position: [0, 0, 0.25], orientation: [0.7071, 0, 0.7071, 0], gripper: open}
#file ../drawer/drawer.flow.yaml
roboflow: 1
name: drawer
description: Drive to the cabinet, open its drawer, and come back.
main: open_and_return
graphs:
  open_and_return:
    start: go
    nodes:
      go:
        navigate: {to: cabinet}
        outputs: {success: open, failure: lost}
      open:
        call: open_drawer
        outputs: {success: back, failure: lost}
      back:
        navigate: {pose: [0.0, 0.0, 0.0]}
        outputs: {success: done, failure: lost}
      done: success
      lost: failure
  open_drawer:
    start: look
    nodes:
      look:
        look_at: {pan: 0.0, tilt: 0.6}
        outputs: {done: pull}
      pull:
        manipulate: {action: pull_handle, similarity: 0.05}
        outputs: {success: opened, not_found: stuck, unreachable: stuck, failure: look}
      opened: success
      stuck: failure
#file actions/block_to_box.action.yaml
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
