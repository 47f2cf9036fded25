roboflow: 1
name: wrong_types
description: [not, a, string]
main: main
actions: [actions]
imports: lib/tools.flow.yaml
graphs:
  main:
    start: go
    nodes:
      go:
        navigate: {to: home}
        outputs: [ok, ok]
      ok: success
  other: just text
