roboflow: 1
name: duplicate_keys
main: main
graphs:
  main:
    start: go
    nodes:
      go: {navigate: {to: home}, outputs: {success: ok, failure: ok, success: ok}}
      ok: success
      ok: failure
