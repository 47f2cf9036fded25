roboflow: 1
name: main_unknown
main: entry
graphs:
  main:
    start: go
    nodes:
      go: {navigate: {to: home}, outputs: {success: ok, failure: ok}}
      ok: success
