roboflow: 1
name: param_navigate
main: main
graphs:
  main:
    start: a
    nodes:
      a: {navigate: {to: home, pose: [0, 0, 0]}, outputs: {success: b, failure: b}}
      b: {navigate: {}, outputs: {success: c, failure: c}}
      c: {navigate: {pose: [1.0, 2.0]}, outputs: {success: d, failure: d}}
      d: {navigate: {pose: [1.0, two, 0]}, outputs: {success: e, failure: e}}
      e: {navigate: {to: [home]}, outputs: {success: f, failure: f}}
      f: {navigate: {to: home, speed: 3}, outputs: {success: ok, failure: ok}}
      ok: success
