roboflow: 1
name: open_drawer_wide
description: >
  open_drawer twice: one pull opens the top drawer 12-16 cm, too little to
  lower a held block past its front; the second pull takes it to about
  23.5 cm (scenarios/drawer/README.md, "A block into the drawer").
main: main
imports:
  - open_drawer.flow.yaml
graphs:
  main:
    start: open
    nodes:
      open:
        call: open_drawer
        outputs: {success: open_more, failure: failed}
      open_more:
        call: open_drawer
        outputs: {success: done, failure: failed}
      done: success
      failed: failure
