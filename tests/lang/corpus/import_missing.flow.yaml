# A call into an import that cannot be read is not a second error.
roboflow: 1
name: import_missing
main: main
imports: [lib/nowhere.flow.yaml]
graphs:
  main:
    start: go
    nodes:
      go: {call: nowhere, outputs: {success: ok, failure: ok}}
      ok: success
