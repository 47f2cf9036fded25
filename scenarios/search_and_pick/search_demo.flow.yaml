roboflow: 1
name: search_demo
description: "Recorded from demo.demo.yaml by roboflow demo."
main: main
graphs:
  main:
    start: look_ahead
    nodes:
      look_ahead:
        look_at: {pan: 0.0, tilt: 0.9}
        next: pick_ahead
      pick_ahead:
        manipulate: {action: pick_right}
        outputs: {success: look_left, not_found: failed, unreachable: failed, failure: failed}
      look_left:
        look_at: {pan: 0.9, tilt: 0.8}
        next: pick_left
      pick_left:
        manipulate: {action: pick_left}
        outputs: {success: done, not_found: failed, unreachable: failed, failure: failed}
      done: success
      failed: failure
