roboflow: 1
name: broken
main: main
graphs:
  main:
    start: go
    nodes:
      go: {navigate: {to: home}, outputs: {success: ok}}
      ok: success
