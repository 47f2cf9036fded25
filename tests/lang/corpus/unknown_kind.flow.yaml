# An unknown kind is one error: no R2/R3/R5/reachable errors follow from it.
roboflow: 1
name: unknown_kind
main: main
graphs:
  main:
    start: go
    nodes:
      go:
        grasp: {object: block}
        outputs: {success: ok, failure: bad}
      ok: success
      bad: failure
