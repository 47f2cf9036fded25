# videoio is linked directly too: the tests read videos back with
# cv::VideoCapture (FFmpeg), an implementation independent of our GIF writer.
roboflow_add_test(traceviz_test
  SOURCES contact_sheet_test.cc gif_test.cc overlay_test.cc trace_frames_test.cc video_test.cc
  DEPS roboflow::traceviz roboflow::render opencv_imgproc opencv_videoio
  TIMEOUT 120)

# Without videoio: it must be loaded only when an MP4 is written.
roboflow_add_test(traceviz_video_module_test
  SOURCES video_module_test.cc
  DEPS roboflow::traceviz)
