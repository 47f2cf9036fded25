roboflow: 1
name: next_on_manipulate
main: main
graphs:
  main:
    start: grab
    nodes:
      grab:
        manipulate: {action: grab}
        next: look
      look:
        look_at: {pan: 0.0, tilt: 0.5}
        next: ok
        outputs: {done: idle}
      idle:
        call: main
      ok: success
