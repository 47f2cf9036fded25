roboflow: 1
name: go_and_put
description: >
  Drive to the table, then the blocks_in_box loop: navigate (arms tucked
  while driving, untucked on arrival), look down, put blocks into the box
  until none is found.
main: main
graphs:
  main:
    start: go
    nodes:
      go:
        navigate: {to: table_1}
        outputs: {success: look_down, failure: stuck}
      look_down:
        look_at: {pan: 0.0, tilt: 0.9}
        next: put_block
      put_block:
        manipulate: {action: block_to_box}
        outputs: {success: look_down, not_found: done, unreachable: stuck, failure: stuck}
      done: success
      stuck: failure
