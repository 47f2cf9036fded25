roboflow: 1
name: import_invalid
main: main
imports: [lib/broken.flow.yaml]
graphs:
  main:
    start: go
    nodes:
      go: {call: broken, outputs: {success: ok, failure: ok}}
      ok: success
