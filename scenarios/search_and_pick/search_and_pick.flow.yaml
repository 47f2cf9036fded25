roboflow: 1
name: search_and_pick
description: >
  The user study's creation task: look around for the red block (ahead,
  left, right); when a look does not find it (the pick's not_found), take
  the next look; when no look here finds it, drive to the next place and
  look around again; once found, pick it up. Made from the recorded
  default program (search_demo.flow.yaml): its pick_ahead's not_found goes
  to the next look instead of failing, a look to the right (the right-arm
  pick again) and a navigation to place_2 follow, and place_2 repeats the
  three looks. A pick that sees the block but cannot reach or hold it
  fails the program: a search that finds and then loses the object is not
  a success.
main: main
graphs:
  main:
    start: look_ahead
    nodes:
      look_ahead:
        look_at: {pan: 0.0, tilt: 0.9}
        next: pick_ahead
      pick_ahead:
        manipulate: {action: pick_right}
        outputs: {success: picked, not_found: look_left, unreachable: stuck, failure: stuck}
      look_left:
        look_at: {pan: 0.9, tilt: 0.8}
        next: pick_left
      pick_left:
        manipulate: {action: pick_left}
        outputs: {success: picked, not_found: look_right, unreachable: stuck, failure: stuck}
      look_right:
        look_at: {pan: -0.9, tilt: 0.8}
        next: pick_right
      pick_right:
        manipulate: {action: pick_right}
        outputs: {success: picked, not_found: go_on, unreachable: stuck, failure: stuck}
      # Not seen from here: the next place, and the same three looks.
      go_on:
        navigate: {to: place_2}
        outputs: {success: look_ahead_2, failure: stuck}
      look_ahead_2:
        look_at: {pan: 0.0, tilt: 0.9}
        next: pick_ahead_2
      pick_ahead_2:
        manipulate: {action: pick_right}
        outputs: {success: picked, not_found: look_left_2, unreachable: stuck, failure: stuck}
      look_left_2:
        look_at: {pan: 0.9, tilt: 0.8}
        next: pick_left_2
      pick_left_2:
        manipulate: {action: pick_left}
        outputs: {success: picked, not_found: look_right_2, unreachable: stuck, failure: stuck}
      look_right_2:
        look_at: {pan: -0.9, tilt: 0.8}
        next: pick_right_2
      pick_right_2:
        manipulate: {action: pick_right}
        outputs: {success: picked, not_found: nowhere, unreachable: stuck, failure: stuck}
      picked: success
      nowhere: failure
      stuck: failure
