roboflow: 1
name: cycle_partner
main: main
imports: [../import_cycle.flow.yaml]
graphs:
  main:
    start: go
    nodes:
      go: {navigate: {to: home}, outputs: {success: ok, failure: bad}}
      ok: success
      bad: failure
