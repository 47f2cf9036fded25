roboflow: 1
name: put_cups_in_box
description: "Recorded from demo.demo.yaml by roboflow demo."
main: main
imports:
  - ../stack_cups/stack_cups.flow.yaml
graphs:
  main:
    start: stack
    nodes:
      stack:
        call: stack_cups
        outputs: {success: look_down, failure: failed}
      look_down:
        look_at: {pan: 0.0, tilt: 0.9}
        next: put_stack
      put_stack:
        manipulate: {action: stack_to_box}
        outputs: {success: done, not_found: failed, unreachable: failed, failure: failed}
      done: success
      failed: failure
