roboflow: 1
description: Neither a name nor a main graph.
graphs:
  main:
    nodes:
      go:
        look_at: {pan: 0.0}
        next: ok
      ok: success
