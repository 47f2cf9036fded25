roboflow: 1
name: throw_cup
description: "Recorded from demo.demo.yaml by roboflow demo."
main: main
graphs:
  main:
    start: look_down
    nodes:
      look_down:
        look_at: {pan: 0.0, tilt: 0.9}
        next: throw_cup
      throw_cup:
        manipulate: {action: cup_to_trash}
        outputs: {success: done, not_found: failed, unreachable: failed, failure: failed}
      done: success
      failed: failure
