roboflow: 1
name: output_target_missing
main: main
graphs:
  main:
    start: go
    nodes:
      go:
        navigate: {to: home}
        outputs: {success: ok, failure: stuck}
      ok: success
