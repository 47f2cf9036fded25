roboflow: 1
name: side_pick
description: "Recorded from side.demo.yaml by roboflow demo."
main: main
graphs:
  main:
    start: look_down
    nodes:
      look_down:
        look_at: {pan: 0.0, tilt: 0.9}
        next: pick_side
      pick_side:
        manipulate: {action: cup_side}
        outputs: {success: done, not_found: failed, unreachable: failed, failure: failed}
      done: success
      failed: failure
