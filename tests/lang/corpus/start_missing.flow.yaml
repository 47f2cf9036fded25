roboflow: 1
name: start_missing
main: main
graphs:
  main:
    nodes:
      go: {navigate: {to: home}, outputs: {success: ok, failure: ok}}
      ok: success
