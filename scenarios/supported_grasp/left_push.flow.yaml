roboflow: 1
name: left_push
description: "Recorded from push.demo.yaml by roboflow demo."
main: main
graphs:
  main:
    start: clear_left
    nodes:
      clear_left:
        manipulate: {action: left_clear}
        outputs: {success: look_down, not_found: failed, unreachable: failed, failure: failed}
      look_down:
        look_at: {pan: 0.5, tilt: 0.9}
        next: push_left
      push_left:
        manipulate: {action: bottle_push}
        outputs: {success: done, not_found: failed, unreachable: failed, failure: failed}
      done: success
      failed: failure
