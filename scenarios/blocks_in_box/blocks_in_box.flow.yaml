roboflow: 1
name: blocks_in_box
description: >
  The paper's Fig. 8(a): look down at the table, put a block into the box,
  and look again until no block is found. Made from the recorded default
  program (put_block_in_box.flow.yaml) by sending put_block's success back
  to look_down and its not_found to the success terminal.
main: main
graphs:
  main:
    start: look_down
    nodes:
      look_down:
        look_at: {pan: 0.0, tilt: 0.9}
        next: put_block
      put_block:
        manipulate: {action: block_to_box}
        outputs: {success: look_down, not_found: done, unreachable: stuck, failure: stuck}
      done: success
      stuck: failure
