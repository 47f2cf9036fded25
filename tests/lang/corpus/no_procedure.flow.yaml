roboflow: 1
name: no_procedure
main: main
graphs:
  main:
    start: ok
    nodes:
      ok: success
