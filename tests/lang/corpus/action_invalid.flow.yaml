# Two nodes name the same invalid action: its file's error is reported once.
roboflow: 1
name: action_invalid
main: main
graphs:
  main:
    start: a
    nodes:
      a:
        manipulate: {action: bad_header}
        outputs: {success: b, not_found: b, unreachable: b, failure: b}
      b:
        manipulate: {action: bad_header}
        outputs: {success: ok, not_found: ok, unreachable: ok, failure: ok}
      ok: success
