# videoio is linked directly too: the tests read videos back with
# cv::VideoCapture (FFmpeg), an implementation independent of our GIF writer.
roboflow_add_test(traceviz_test
  SOURCES contact_sheet_test.cc gif_test.cc overlay_test.cc trace_frames_test.cc video_test.cc
  DEPS roboflow::traceviz roboflow::render opencv_imgproc opencv_videoio
  TIMEOUT 120)
