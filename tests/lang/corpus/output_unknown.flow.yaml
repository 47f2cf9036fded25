roboflow: 1
name: output_unknown
main: main
graphs:
  main:
    start: look
    nodes:
      look:
        look_at: {pan: 0.0, tilt: 0.5}
        outputs: {done: go, success: go}
      go:
        navigate: {to: home}
        outputs: {success: ok, failed: bad, failure: bad}
      ok: success
      bad: failure
