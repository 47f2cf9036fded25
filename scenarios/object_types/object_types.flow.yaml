roboflow: 1
name: object_types
description: >
  The paper's Sec. IV-B.2: the blocks-in-box program
  (../blocks_in_box/blocks_in_box.flow.yaml) and its recorded action
  (../blocks_in_box/actions/block_to_box.action.yaml, taught on one 5 cm
  block), with put_block's landmark-match threshold edited from the action's
  0.075 m to 0.12 m so that larger blocks match the taught block too.
main: main
actions: ../blocks_in_box/actions
graphs:
  main:
    start: look_down
    nodes:
      look_down:
        look_at: {pan: 0.0, tilt: 0.9}
        next: put_block
      put_block:
        manipulate: {action: block_to_box, similarity: 0.12}
        outputs: {success: look_down, not_found: done, unreachable: stuck, failure: stuck}
      done: success
      stuck: failure
