roboflow: 1
name: nav_retry
description: >
  The paper's error handling for navigation (Sec. IV-B.5): drive to the
  table; when the way is blocked, move back a little and try again, at most
  twice, then give up.
main: main
graphs:
  main:
    start: go
    nodes:
      go:
        navigate: {to: table_1}
        outputs: {success: arrived, failure: back_off}
      back_off:
        navigate: {by: [-0.3, 0.0, 0.0]}
        outputs: {success: retry, failure: retry}
      retry:
        navigate: {to: table_1}
        outputs: {success: arrived, failure: back_off_again}
      back_off_again:
        navigate: {by: [-0.3, 0.0, 0.0]}
        outputs: {success: last_try, failure: last_try}
      last_try:
        navigate: {to: table_1}
        outputs: {success: arrived, failure: gave_up}
      arrived: success
      gave_up: failure
