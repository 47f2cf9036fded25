roboflow: 1
name: trash_cleanup
description: >
  The paper's Fig. 7(a) trash clean-up: drive to each table in turn; at each,
  look down and throw every paper cup found there into the trash can beside
  the table, until none is found (or the one found is out of reach: it is
  skipped); then go on to the next table. Made from the recorded default
  program (throw_cup.flow.yaml): its look_down and throw_cup became the
  clear_table graph, throw_cup's success leads back to look_down, and main
  calls it at each table. A drive that fails backs off 30 cm and tries once
  more (as scenarios/nav_retry).
main: main
graphs:
  main:
    start: go_1
    nodes:
      go_1:
        navigate: {to: table_1}
        outputs: {success: clear_1, failure: back_off_1}
      back_off_1:
        navigate: {by: [-0.3, 0.0, 0.0]}
        outputs: {success: retry_1, failure: retry_1}
      retry_1:
        navigate: {to: table_1}
        outputs: {success: clear_1, failure: stuck}
      clear_1:
        call: clear_table
        outputs: {success: go_2, failure: stuck}
      go_2:
        navigate: {to: table_2}
        outputs: {success: clear_2, failure: back_off_2}
      back_off_2:
        navigate: {by: [-0.3, 0.0, 0.0]}
        outputs: {success: retry_2, failure: retry_2}
      retry_2:
        navigate: {to: table_2}
        outputs: {success: clear_2, failure: stuck}
      clear_2:
        call: clear_table
        outputs: {success: done, failure: stuck}
      done: success
      stuck: failure
  clear_table:
    start: look_down
    nodes:
      look_down:
        look_at: {pan: 0.0, tilt: 0.9}
        next: throw_cup
      throw_cup:
        manipulate: {action: cup_to_trash}
        outputs: {success: look_down, not_found: cleared, unreachable: skipped, failure: dropped}
      # No cup left that matches the demonstration's (a bottle is no cup).
      cleared: success
      # The cup found is out of the arm's reach from the table's location:
      # leave it and go on to the next table.
      skipped: success
      dropped: failure
