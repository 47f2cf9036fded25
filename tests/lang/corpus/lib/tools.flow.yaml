# A valid library used by the corpus programs.
roboflow: 1
name: tools
main: scan
graphs:
  scan:
    start: left
    nodes:
      left: {look_at: {pan: 0.8, tilt: 0.6}, next: right}
      right: {look_at: {pan: -0.8, tilt: 0.6}, next: grab}
      grab:
        manipulate: {action: grab}
        outputs: {success: ok, not_found: left, unreachable: bad, failure: bad}
      ok: success
      bad: failure
