roboflow: 1
name: param_manipulate
main: main
graphs:
  main:
    start: a
    nodes:
      a:
        manipulate: {action: grab, similarity: 0}
        outputs: {success: b, not_found: b, unreachable: b, failure: b}
      b:
        manipulate: {action: grab, similarity: -0.1}
        outputs: {success: c, not_found: c, unreachable: c, failure: c}
      c:
        manipulate: {action: grab, similarity: wide}
        outputs: {success: d, not_found: d, unreachable: d, failure: d}
      d:
        manipulate: {similarity: 0.1}
        outputs: {success: e, not_found: e, unreachable: e, failure: e}
      e:
        manipulate: {action: ''}
        outputs: {success: ok, not_found: ok, unreachable: ok, failure: ok}
      ok: success
