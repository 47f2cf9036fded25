# What a job is and what it produced: the files a job reads and its stable
# id, and the typed result record (ToJson / FromJson). Shared by `roboflow
# run`, which writes records, and `roboflow batch`, which reads them; it
# never links the simulator.
file(GLOB roboflow_record_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
roboflow_add_module(record
  SOURCES ${roboflow_record_sources}
  PUBLIC_DEPS roboflow::lang roboflow::scenario nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt)
