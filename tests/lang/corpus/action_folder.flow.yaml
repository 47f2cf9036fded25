# The actions folder is relative to this file; grab exists only in actions/.
roboflow: 1
name: action_folder
main: main
actions: lib/
graphs:
  main:
    start: a
    nodes:
      a:
        manipulate: {action: grab}
        outputs: {success: b, not_found: b, unreachable: b, failure: b}
      b:
        manipulate: {action: Grab}
        outputs: {success: ok, not_found: ok, unreachable: ok, failure: ok}
      ok: success
