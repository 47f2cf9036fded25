# The result record (ToJson / FromJson) and what a job reads and its id.
roboflow_add_test(record_test
  SOURCES run_record_test.cc job_id_test.cc
  DEPS roboflow::record
  TIMEOUT 60)
