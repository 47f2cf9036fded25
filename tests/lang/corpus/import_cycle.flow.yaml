roboflow: 1
name: import_cycle
main: main
imports: [lib/cycle_partner.flow.yaml]
graphs:
  main:
    start: go
    nodes:
      go: {call: cycle_partner, outputs: {success: ok, failure: ok}}
      ok: success
