roboflow: 1
name: call_unknown
main: main
imports: [lib/tools.flow.yaml]
graphs:
  main:
    start: one
    nodes:
      one: {call: helpr, outputs: {success: two, failure: bad}}
      two: {call: tools.sweep, outputs: {success: three, failure: bad}}
      three: {call: tool.scan, outputs: {success: four, failure: bad}}
      four: {call: Bad-Target, outputs: {success: five, failure: bad}}
      five: {call: [helper], outputs: {success: ok, failure: bad}}
      ok: success
      bad: failure
  helper:
    start: go
    nodes:
      go: {navigate: {to: home}, outputs: {success: ok, failure: ok}}
      ok: success
