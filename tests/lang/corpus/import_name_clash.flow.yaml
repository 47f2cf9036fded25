# 'tools' is both a graph of this file and the name of an import.
roboflow: 1
name: import_name_clash
main: main
imports:
  - lib/tools.flow.yaml
  - lib/../lib/tools.flow.yaml
graphs:
  main:
    start: go
    nodes:
      go: {call: tools, outputs: {success: ok, failure: ok}}
      ok: success
  tools:
    start: go
    nodes:
      go: {navigate: {to: home}, outputs: {success: ok, failure: ok}}
      ok: success
