roboflow: 1
name: no_success
main: main
graphs:
  main:
    start: go
    nodes:
      go: {navigate: {to: home}, outputs: {success: bad, failure: bad}}
      bad: failure
