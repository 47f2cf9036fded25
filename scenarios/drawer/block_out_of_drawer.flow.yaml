roboflow: 1
name: block_out_of_drawer
description: >
  Recorded from block_out_of_drawer.demo.yaml by roboflow demo, then edited:
  a take-out that finds no block, or cannot reach it, shuts the drawer again
  before the program fails (the drawer ends closed, as it started).
main: main
imports:
  - open_drawer_full.flow.yaml
  - close_drawer.flow.yaml
graphs:
  main:
    start: open
    nodes:
      open:
        call: open_drawer_full
        outputs: {success: look, failure: failed}
      look:
        look_at: {pan: -0.2, tilt: 1.0}
        next: take_out
      take_out:
        manipulate: {action: block_out_of_drawer}
        outputs: {success: close, not_found: shut_and_fail, unreachable: shut_and_fail, failure: failed}
      close:
        call: close_drawer
        outputs: {success: done, failure: failed}
      shut_and_fail:
        call: close_drawer
        outputs: {success: failed, failure: failed}
      done: success
      failed: failure
