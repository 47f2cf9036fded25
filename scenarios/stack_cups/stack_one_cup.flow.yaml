roboflow: 1
name: stack_one_cup
description: "Recorded from demo.demo.yaml by roboflow demo."
main: main
graphs:
  main:
    start: look_down
    nodes:
      look_down:
        look_at: {pan: 0.0, tilt: 0.9}
        next: stack_cup
      stack_cup:
        manipulate: {action: cup_into_cup}
        outputs: {success: done, not_found: failed, unreachable: failed, failure: failed}
      done: success
      failed: failure
