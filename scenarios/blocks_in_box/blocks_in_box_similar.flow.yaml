roboflow: 1
name: blocks_in_box_similar
description: >
  blocks_in_box.flow.yaml with a raised landmark-match threshold on
  put_block (0.2 m instead of the action's 0.075 m): objects far from the
  demonstrated 5 cm block, such as a 15 cm block, now match too.
main: main
graphs:
  main:
    start: look_down
    nodes:
      look_down:
        look_at: {pan: 0.0, tilt: 0.9}
        next: put_block
      put_block:
        manipulate: {action: block_to_box, similarity: 0.2}
        outputs: {success: look_down, not_found: done, unreachable: stuck, failure: stuck}
      done: success
      stuck: failure
