roboflow: 1
name: top_pick
description: "Recorded from top.demo.yaml by roboflow demo."
main: main
graphs:
  main:
    start: look_down
    nodes:
      look_down:
        look_at: {pan: 0.0, tilt: 0.9}
        next: pick_top
      pick_top:
        manipulate: {action: cup_top}
        outputs: {success: done, not_found: failed, unreachable: failed, failure: failed}
      done: success
      failed: failure
