# 'a' and 'b' feed each other, so each has an incoming edge, but neither can be reached.
roboflow: 1
name: unreachable
main: main
graphs:
  main:
    start: go
    nodes:
      go: {navigate: {to: home}, outputs: {success: ok, failure: ok}}
      a: {look_at: {pan: 0.0, tilt: 0.5}, next: b}
      b: {navigate: {to: table}, outputs: {success: a, failure: ok}}
      ok: success
