roboflow: 1
name: right_pick
description: "Recorded from pick.demo.yaml by roboflow demo."
main: main
graphs:
  main:
    start: look_down
    nodes:
      look_down:
        look_at: {pan: 0.0, tilt: 0.9}
        next: pick_right
      pick_right:
        manipulate: {action: bottle_pick}
        outputs: {success: done, not_found: failed, unreachable: failed, failure: failed}
      done: success
      failed: failure
