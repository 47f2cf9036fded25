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
