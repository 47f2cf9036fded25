# 'no' and 'on' are booleans to YAML 1.1 libraries.
roboflow: 1
name: boolean_name
main: main
graphs:
  main:
    start: on
    nodes:
      on: {navigate: {to: home}, outputs: {success: yes, failure: no}}
      yes: success
      no: failure
