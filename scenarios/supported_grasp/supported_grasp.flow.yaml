roboflow: 1
name: supported_grasp
description: >
  The paper's Fig. 8(c): pick the bottle with the right arm if it can;
  when that pick is unreachable, push the bottle 13 cm towards the robot's
  right with the left arm and look again, in a loop. First the left hand is
  raised out of the camera's view and out of the right arm's way (where it
  also ends every push). A push that cannot be made (the bottle out of the
  left arm's reach too) or a pick or push that fails ends in failure.
main: main
graphs:
  main:
    start: clear_left
    nodes:
      clear_left:
        manipulate: {action: left_clear}
        outputs: {success: look_down, unreachable: stuck, not_found: stuck, failure: stuck}
      look_down:
        look_at: {pan: 0.5, tilt: 0.9}
        next: pick_right
      pick_right:
        manipulate: {action: bottle_pick}
        outputs: {success: done, unreachable: push_left, failure: stuck, not_found: stuck}
      push_left:
        manipulate: {action: bottle_push}
        outputs: {success: look_down, unreachable: stuck, not_found: stuck, failure: stuck}
      done: success
      stuck: failure
