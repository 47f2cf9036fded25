roboflow: 1
name: not_yaml
main: main
graphs: [main, {start: go
