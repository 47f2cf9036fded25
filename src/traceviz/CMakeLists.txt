# Trace images of runs: captions and perceived-box overlays, contact sheets,
# and sim-time-sampled videos (MP4 through OpenCV's FFmpeg writer, or our own
# GIF encoder). The MP4 writer is a module of its own, libroboflow_mp4.so
# beside the roboflow binary, which video.cc loads with dlopen only when an
# MP4 is asked for: OpenCV's videoio brings ~240 shared libraries (FFmpeg,
# GStreamer, GDAL, ...) that every process linking it would load at start
# (docs/batch.md "Lean workers"). On Debian's OpenCV 4.6 videoio brings no
# libEGL, so rendering processes can load it (see docs/trace_images.md;
# tests/traceviz checks /proc/self/maps). Never add highgui here.
roboflow_add_module(traceviz
  SOURCES contact_sheet.cc drawing.cc gif.cc overlay.cc trace_frames.cc video.cc
  PUBLIC_DEPS roboflow::render roboflow::interpreter Eigen3::Eigen opencv_core
  PRIVATE_DEPS opencv_imgproc fmt::fmt ${CMAKE_DL_LIBS})

add_library(roboflow_mp4 MODULE mp4_module.cc)
target_link_libraries(roboflow_mp4 PRIVATE opencv_videoio opencv_core roboflow_warnings)
target_include_directories(roboflow_mp4 SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
set_target_properties(roboflow_mp4 PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_dependencies(roboflow_traceviz roboflow_mp4)
target_compile_definitions(roboflow_traceviz PRIVATE ROBOFLOW_MP4_MODULE="$<TARGET_FILE:roboflow_mp4>")
