roboflow: 1
name: adaptive_grasp
description: >
  The paper's Fig. 7(d): look down, pick the cup from the side; when that
  fails or cannot be reached, pick it from the top. Made from the two
  recorded default programs (side_pick.flow.yaml, top_pick.flow.yaml) by
  sending pick_side's failure and unreachable to pick_top.
main: main
graphs:
  main:
    start: look_down
    nodes:
      look_down:
        look_at: {pan: 0.0, tilt: 0.9}
        next: pick_side
      pick_side:
        manipulate: {action: cup_side}
        outputs: {success: done, not_found: stuck, unreachable: pick_top, failure: pick_top}
      pick_top:
        manipulate: {action: cup_top}
        outputs: {success: done, not_found: stuck, unreachable: stuck, failure: stuck}
      done: success
      stuck: failure
