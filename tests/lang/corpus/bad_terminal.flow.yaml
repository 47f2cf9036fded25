roboflow: 1
name: bad_terminal
main: main
graphs:
  main:
    start: go
    nodes:
      go: {navigate: {to: home}, outputs: {success: ok, failure: bad}}
      ok: sucess
      bad: [failure]
