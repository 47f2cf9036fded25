roboflow: 1
name: param_look_at
main: main
graphs:
  main:
    start: a
    nodes:
      a: {look_at: {pan: 3.2, tilt: 0.5}, next: b}
      b: {look_at: {pan: 0.0, tilt: -0.6}, next: c}
      c: {look_at: {pan: -3.007, tilt: 1.396}, next: d}
      d: {look_at: {pan: '0.5', tilt: [1]}, next: e}
      e: {look_at: {pan: .nan, tilt: 1.4}, next: f}
      f: {look_at: [0.0, 0.5], next: g}
      g: {navigate: {to: home}, outputs: {success: ok, failure: ok}}
      ok: success
