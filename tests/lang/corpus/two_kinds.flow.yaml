roboflow: 1
name: two_kinds
main: main
graphs:
  main:
    start: go
    nodes:
      go:
        navigate: {to: home}
        look_at: {pan: 0.0, tilt: 0.5}
        speed: 2
        outputs: {success: ok, failure: ok}
      ok: success
