roboflow_add_test(yaml_test SOURCES reader_test.cc writer_test.cc DEPS roboflow::yaml)
