roboflow: 1
name: stack_cups
description: >
  The paper's Fig. 8(a) structure with two cup landmarks: look down at the
  table, pick a free cup and drop it into another cup (or the stack), and
  look again until the action's two cups are not found any more (one stack
  is left). Made from the recorded default program (stack_one_cup.flow.yaml)
  by sending stack_cup's success back to look_down and its not_found to the
  success terminal.
main: main
graphs:
  main:
    start: look_down
    nodes:
      look_down:
        look_at: {pan: 0.0, tilt: 0.9}
        next: stack_cup
      stack_cup:
        manipulate: {action: cup_into_cup}
        outputs: {success: look_down, not_found: done, unreachable: stuck, failure: stuck}
      done: success
      stuck: failure
