roboflow: 1
name: block_in_drawer
description: >
  Recorded from block_in_drawer.demo.yaml by roboflow demo, then edited: a
  put that finds no block, or cannot reach it, shuts the drawer again before
  the program fails (the drawer ends closed, as it started).
main: main
imports:
  - open_drawer_wide.flow.yaml
  - close_drawer.flow.yaml
graphs:
  main:
    start: open
    nodes:
      open:
        call: open_drawer_wide
        outputs: {success: look, failure: failed}
      look:
        look_at: {pan: -0.2, tilt: 1.0}
        next: put_in
      put_in:
        manipulate: {action: block_into_drawer}
        outputs: {success: close, not_found: shut_and_fail, unreachable: shut_and_fail, failure: failed}
      close:
        call: close_drawer
        outputs: {success: done, failure: failed}
      shut_and_fail:
        call: close_drawer
        outputs: {success: failed, failure: failed}
      done: success
      failed: failure
