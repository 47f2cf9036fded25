roboflow: 1
name: open_drawer
description: Pull the cabinet's top drawer open by its marker.
main: main
graphs:
  main:
    start: look
    nodes:
      look:
        look_at: {pan: 0.0, tilt: 0.6}
        next: pull
      pull:
        manipulate: {action: pull_drawer}
        outputs: {success: done, not_found: stuck, unreachable: stuck, failure: stuck}
      done: success
      stuck: failure
