# Trace images of runs: captions and perceived-box overlays, contact sheets,
# and sim-time-sampled videos (MP4 through OpenCV's FFmpeg writer, or our own
# GIF encoder). videoio is linked on purpose: on Debian's OpenCV 4.6 it brings
# FFmpeg and GStreamer but no libEGL, so rendering processes can use it (see
# docs/trace_images.md; tests/traceviz checks /proc/self/maps). Never add
# highgui here.
roboflow_add_module(traceviz
  SOURCES contact_sheet.cc drawing.cc gif.cc overlay.cc trace_frames.cc video.cc
  PUBLIC_DEPS roboflow::render roboflow::interpreter Eigen3::Eigen opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_videoio fmt::fmt)
