roboflow: 1
name: main_unknown
main: entry
graphs:
  main:
    start: go
    nodes:
      go: {navigate: {to: home}, outputs: {success: ok, failure: ok}}
      ok: success
#file actions/bad_header.action.yaml
# not an action: the kind key is missing
name: bad_header
arm: right
#file actions/grab.action.yaml
roboflow_action: 1
name: grab
arm: right
landmarks:
  block: {dims: [0.05, 0.05, 0.05]}
steps:
  - {frame: block, position: [0, 0, 0.05], orientation: [1, 0, 0, 0], gripper: open}
  - {frame: block, position: [0, 0, 0.0], orientation: [1, 0, 0, 0], gripper: closed}
#file lib/actions/grab.action.yaml
roboflow_action: 1
name: grab
arm: right
landmarks:
  block: {dims: [0.05, 0.05, 0.05]}
steps:
  - {frame: block, position: [0, 0, 0.05], orientation: [1, 0, 0, 0], gripper: open}
  - {frame: block, position: [0, 0, 0.0], orientation: [1, 0, 0, 0], gripper: closed}
#file lib/broken.flow.yaml
roboflow: 1
name: broken
main: main
graphs:
  main:
    start: go
    nodes:
      go: {navigate: {to: home}, outputs: {success: ok}}
      ok: success
#file lib/cycle_partner.flow.yaml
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
#file lib/tools.flow.yaml
# A valid library used by the corpus programs.
roboflow: 1
name: tools
main: scan
graphs:
  scan:
    start: left
    nodes:
      left: {look_at: {pan: 0.8, tilt: 0.6}, next: right}
      right: {look_at: {pan: -0.8, tilt: 0.6}, next: grab}
      grab:
        manipulate: {action: grab}
        outputs: {success: ok, not_found: left, unreachable: bad, failure: bad}
      ok: success
      bad: failure
