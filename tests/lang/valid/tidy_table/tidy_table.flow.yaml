# The first example of docs/language.md.
roboflow: 1
name: tidy_table
description: Keep putting blocks into the box until none is left.
main: main
graphs:
  main:
    start: look
    nodes:
      look:
        look_at: {pan: 0.0, tilt: 0.9}
        next: put
      put:
        manipulate: {action: block_to_box}
        outputs: {success: look, not_found: finished, unreachable: gave_up, failure: gave_up}
      finished: success
      gave_up: failure
