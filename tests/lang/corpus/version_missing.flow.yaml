name: version_missing
main: main
graphs: {}
