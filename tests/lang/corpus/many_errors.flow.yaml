# Independent errors in several graphs are all reported in one pass.
roboflow: 1
name: many_errors
main: main
graphs:
  main:
    start: look
    nodes:
      look: {look_at: {pan: 0.0, tilt: 2.0}, next: grab}
      grab:
        manipulate: {action: grab}
        outputs: {success: done, not_found: look, unreachable: gone}
      done: success
  second:
    start: go
    nodes:
      go: {navigate: {to: home}, outputs: {success: bad, failure: bad}}
      bad: failure
      lonely: success
  third:
    nodes:
      ok: success
