roboflow: 1                      # format version, required, integer 1
name: blocks_in_box              # required, [a-z][a-z0-9_]*
description: Put every block on the table into the box.   # optional
main: main                       # required: the entry graph
actions: actions/                # optional: folder of *.action.yaml files,
                                 # relative to this file (default "actions/")
imports:                         # optional: other program files
  - ../drawer/drawer.flow.yaml
graphs:
  main:
    start: look_down             # the start terminal's one output
    nodes:
      look_down:
        look_at: {pan: 0.0, tilt: 0.9}
        next: put_block          # single-output shorthand for  outputs: {done: X}
      put_block:
        manipulate: {action: block_to_box}
        outputs: {success: look_down, not_found: done, unreachable: stuck, failure: stuck}
      done: success              # a success terminal
      stuck: failure             # a failure terminal
