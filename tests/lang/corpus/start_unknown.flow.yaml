roboflow: 1
name: start_unknown
main: main
graphs:
  main:
    start: gone
    nodes:
      go: {navigate: {to: home}, outputs: {success: ok, failure: ok}}
      ok: success
