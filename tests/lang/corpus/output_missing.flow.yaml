roboflow: 1
name: output_missing
main: main
graphs:
  main:
    start: grab
    nodes:
      grab:
        manipulate: {action: grab}
        outputs: {success: ok, failure: bad}
      ok: success
      bad: failure
