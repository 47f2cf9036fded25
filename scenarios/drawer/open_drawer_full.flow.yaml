roboflow: 1
name: open_drawer_full
description: "Recorded from open_drawer_full.demo.yaml by roboflow demo."
main: main
graphs:
  main:
    start: look
    nodes:
      look:
        look_at: {pan: -0.2, tilt: 0.75}
        next: open
      open:
        manipulate: {action: pull_drawer_full}
        outputs: {success: done, not_found: failed, unreachable: failed, failure: failed}
      done: success
      failed: failure
