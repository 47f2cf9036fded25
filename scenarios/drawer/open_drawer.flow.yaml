roboflow: 1
name: open_drawer
description: "Recorded from open_drawer.demo.yaml by roboflow demo."
main: main
graphs:
  main:
    start: look
    nodes:
      look:
        look_at: {pan: 0.0, tilt: 0.75}
        next: open
      open:
        manipulate: {action: pull_drawer}
        outputs: {success: done, not_found: failed, unreachable: failed, failure: failed}
      done: success
      failed: failure
