roboflow: 1
name: no_inputs
main: main
graphs:
  main:
    start: go
    nodes:
      go: {navigate: {to: home}, outputs: {success: ok, failure: ok}}
      orphan: {look_at: {pan: 0.0, tilt: 0.5}, next: ok}
      ok: success
      unused_failure: failure
