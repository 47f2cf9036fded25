# Every form the format allows: each node kind, next and outputs: {done: X},
# calls of a local graph, an import (its main graph) and import.graph, a
# navigate by location and by pose, a similarity override, another actions
# folder, flow and block style, quoted terminals.
roboflow: 1
name: all_forms
description: "Tidy the table: scan, fetch, and drop into the trash."
main: main
actions: moves
imports: [../drawer/drawer.flow.yaml]
graphs:
  main:
    start: scan
    nodes:
      scan: {call: scan_table, outputs: {success: fetch, failure: give_up}}
      fetch:
        manipulate: {action: pick_block, similarity: 0.1}
        outputs:
          success: to_trash
          not_found: open_drawer
          unreachable: give_up
          failure: scan
      open_drawer: {call: drawer, outputs: {success: pull_again, failure: give_up}}
      pull_again: {call: drawer.open_drawer, outputs: {success: scan, failure: give_up}}
      to_trash:
        navigate: {to: trash}
        outputs: {success: drop, failure: give_up}
      drop:
        manipulate: {action: drop_block}
        outputs: {success: home, not_found: home, unreachable: home, failure: home}
      home:
        navigate: {pose: [0.0, -0.5, 3.1416]}
        outputs: {success: finished, failure: give_up}
      finished: 'success'
      give_up: "failure"
  scan_table:
    start: left
    nodes:
      left:
        look_at: {pan: 0.6, tilt: 0.9}
        outputs: {done: right}
      right: {look_at: {pan: -0.6, tilt: 0.9}, next: seen}
      seen: success
