# Batch evaluation: suites expanded into jobs with stable ids, worker
# processes, resumable results.jsonl, summary.csv, report.html, shard merge
# and regression compare. Reads the result records through roboflow::record;
# never links the simulator. libpng, libjpeg and OpenCV's imgproc: thumbnails
# of trace images in the report (not imgcodecs: report_images.cc says why).
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
file(GLOB roboflow_batch_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
roboflow_add_module(batch
  SOURCES ${roboflow_batch_sources}
  PUBLIC_DEPS roboflow::core roboflow::record nlohmann_json::nlohmann_json
  PRIVATE_DEPS roboflow::scenario roboflow::lang roboflow::interpreter roboflow::authoring yaml-cpp fmt::fmt
    PNG::PNG JPEG::JPEG opencv_imgproc opencv_core)
