roboflow: 1
name: action_missing
main: main
graphs:
  main:
    start: grab
    nodes:
      grab:
        manipulate: {action: pick_cup}
        outputs: {success: ok, not_found: ok, unreachable: ok, failure: ok}
      ok: success
