roboflow: 1
name: Bad-Names
main: Main
graphs:
  Main:
    start: look-down
    nodes:
      look-down: {look_at: {pan: 0.0, tilt: 0.9}, next: done}
      done: success
