roboflow: 2
name: version_unsupported
main: main
future_key: everything else is not judged
