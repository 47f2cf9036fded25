roboflow: 1
name: put_block_in_box
description: "Recorded from demo.demo.yaml by roboflow demo."
main: main
graphs:
  main:
    start: look_down
    nodes:
      look_down:
        look_at: {pan: 0.0, tilt: 0.9}
        next: put_block
      put_block:
        manipulate: {action: block_to_box}
        outputs: {success: done, not_found: failed, unreachable: failed, failure: failed}
      done: success
      failed: failure
